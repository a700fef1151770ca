# A pile moving through nothing: 5 cm of air above a row of discs (no gravity), then 0.5 mm into it.
# The rows while the tip is in the air must carry no force.
name: empty_drive
solver: {method: box2d}
gravity: [0, 0]
container: {width: 0.2, height: 0.1}
sample:
  discs: [[0.135, 0.003, 0.003], [0.142, 0.003, 0.003], [0.149, 0.003, 0.003], [0.156, 0.003, 0.003], [0.163, 0.003, 0.003]]
preparation:
  settle: {max_time: 0}
  compact: {enabled: false}
piles:
  - {name: p, shape: triangular, width: 0.02, x: 0.15, start_gap: 0.05, depth: 0.0005, speed: 1.0}
output: {series_every: 0.001, images: false, vtk: false}
