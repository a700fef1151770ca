# Friction 0 everywhere: only tip faces can resist a vertical push (the frictionless-shaft check).
name: frictionless_drive
solver: {method: box2d, time_step: 5.0e-5}
breakage: {enabled: false}
material: {friction: 0}
container: {width: 0.08, height: 0.10, friction: 0}
sample:
  generate: {count: 200, radius: 0.002}
preparation:
  settle: {max_time: 0.3}
  compact: {enabled: false}
piles:
  - {name: p, shape: flat, width: 0.016, x: 0.04, depth: 0.02, advance_per_step: 2.0e-5, friction: 0}
output: {series_every: 0.002, images: false, vtk: false}
