# A small complete run for the output-file and determinism tests: 200 discs, a flat pile 2 cm down.
name: tiny_drive
solver: {method: box2d, time_step: 5.0e-5}
breakage: {strength_at_1mm: 6.0e5}
container: {width: 0.08, height: 0.14}
sample:
  generate: {count: 200, radius: 0.002}
preparation:
  settle: {max_time: 0.3}
  compact: {force_fraction: 0.3}
piles:
  - {name: p, shape: flat, width: 0.016, x: 0.04, depth: 0.02, advance_per_step: 1.0e-5}
output:
  series_every: 0.002
  final_average: 0.005
  images: false
  vtk: false
