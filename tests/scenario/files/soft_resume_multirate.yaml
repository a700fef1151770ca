# The soft resume scene (soft_resume.yaml) at the soft paper scenarios' numerics: multi-rate
# sub-steps (solver.multirate_levels 6, safety 0.4), breakage judged at the sub-steps, fragments kept
# to the fifth generation, PFC's local damping at a fixed 2e-6 s step. Driven deeper, so that the kill
# lands where fragments of several generations move on finer levels: a resumed run's broad phase
# holds other candidate pairs that are apart than the run that was never stopped, and the
# multi-rate step must not depend on them (docs/multirate.md).
name: soft_resume_multirate
gravity: [0.0, -100.0]
solver: {method: soft, time_step: 2.0e-6, damping: 0.7, viscous_damping: 0, multirate_levels: 6, safety: 0.4}
breakage: {strength_at_1mm: 2.0e5, min_fragment_radius: 9.0e-5, judge_sub_steps: true}
container: {width: 0.04, height: 0.05}
sample:
  generate: {count: 60, radius: 0.002}
preparation:
  settle: {max_time: 0.03}
  compact: {enabled: false}
piles:
  - {name: p, shape: flat, width: 0.01, x: 0.02, depth: 0.012, speed: 0.4}
output:
  series_every: 0.0005
  final_average: 0.002
  images: false
  vtk: false
  checkpoint_every: 1.0e-9      # written at every checkpoint step (the test kills right after one)
