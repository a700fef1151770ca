# A small soft-method bed settling on frictionless walls: the floor alone carries the weight.
name: soft_settle
solver: {method: soft}
# Local damping (0.7) lets a falling disc accelerate at 0.3 g and the bed creeps for a while: it
# is judged settled at 1e-5 m/s (after about 1 s), when the floor carries the weight to 0.4 %.
container: {width: 0.03, height: 0.06, friction: 0.0}
sample:
  generate: {count: 40, radius: 0.002}
preparation:
  settle: {max_time: 3.0, speed_tolerance: 1.0e-5}
  compact: {enabled: false}
piles: []
output: {images: false, vtk: false}
