# The soft method's resume scene: a small bed settles and is driven into until discs crush, with
# checkpoint steps every 1000 steps, each written (the test kills right after one of them).
# Gravity is ten times the Earth's so that the discs, placed apart, are in contact within a few
# thousand steps: the checkpoints of the settling hold shear springs (about 15 at step 9,000), as
# those of the drive do (30-40), so that a resume test can see them lost.
name: soft_resume
gravity: [0.0, -100.0]
solver: {method: soft}
breakage: {strength_at_1mm: 2.0e5}
container: {width: 0.04, height: 0.05}
sample:
  generate: {count: 60, radius: 0.002}
preparation:
  settle: {max_time: 0.03}
  compact: {enabled: false}
piles:
  - {name: p, shape: flat, width: 0.01, x: 0.02, depth: 0.006, speed: 0.4}
output:
  series_every: 0.0005
  final_average: 0.002
  images: false
  vtk: false
  checkpoint_every: 1.0e-9      # written at every checkpoint step (the test kills right after one)
