# A drive long enough to be killed in the middle (a few seconds), checkpointing often.
name: resume_drive
solver: {method: box2d, time_step: 5.0e-5}
breakage: {strength_at_1mm: 6.0e5}
container: {width: 0.08, height: 0.10}
sample:
  generate: {count: 200, radius: 0.002}
preparation:
  settle: {max_time: 0.3}
  compact: {force_fraction: 0.3}
piles:
  - {name: p, shape: flat, width: 0.016, x: 0.04, depth: 0.03, advance_per_step: 2.0e-6}
output:
  series_every: 0.0005
  final_average: 0.005
  images: false
  vtk: false
  checkpoint_every: 1.0e-9      # a checkpoint written at every checkpoint step: a kill from outside lands on any
