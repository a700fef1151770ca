# The Brazilian test through the binary: one disc of radius 1 mm on the floor, no gravity,
# squeezed by a flat pile moving at 0.01 m/s. It must break at P = pi L sigma r = 9425 N.
name: brazilian_1mm
solver: {method: box2d}
gravity: [0, 0]
container: {width: 0.03, height: 0.03}
sample:
  discs: [[0.015, 0.001, 0.001]]
preparation:
  settle: {max_time: 0}
  compact: {enabled: false}
piles:
  - name: press
    shape: flat
    width: 0.004
    x: 0.015
    start_gap: 0.00002
    speed: 0.01                       # m/s: 3.7e-7 m per step at the 1 mm disc's box2d auto step (3.65e-5 s)
    depth: 0.0005
output:
  series_every: 0.00001
  images: false
  vtk: false
