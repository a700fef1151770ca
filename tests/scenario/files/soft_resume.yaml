# The soft method's resume scene: a small bed settles and is driven into until discs crush, with
# checkpoint steps every 1000 steps, each written (the test kills right after one of them).
name: soft_resume
solver: {method: soft}
breakage: {strength_at_1mm: 2.0e5}
container: {width: 0.04, height: 0.05}
sample:
  generate: {count: 60, radius: 0.002}
preparation:
  settle: {max_time: 0.02}
  compact: {enabled: false}
piles:
  - {name: p, shape: flat, width: 0.01, x: 0.02, depth: 0.006, advance_per_step: 1.0e-6}
output:
  series_every: 0.0005
  final_average: 0.002
  images: false
  vtk: false
  checkpoint_every: 1.0e-9      # written at every checkpoint step (the test kills right after one)
