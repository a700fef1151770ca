# 200 discs of 2 mm settling in a frictionless box, no compaction: at rest the floor alone carries
# the whole weight (docs/preparation.md). Settling ends when the fastest disc is below the default
# 1 mm/s and the container carries the weight to within the default 0.5 %.
name: rest_settle
solver: {method: box2d}
container: {width: 0.06, height: 0.1, friction: 0.0}
sample:
  generate: {count: 200, radius: 0.002}
preparation:
  settle: {max_time: 3.0}
  compact: {enabled: false}
piles: []
output: {images: false, vtk: false}
