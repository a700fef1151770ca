# expect 2: piles.0.vertices: the pile is 0.1 m wide, wider than the container (0.08 m)
# a polygon's extent comes from its vertices: the error names them, not piles.0.width (never set)
container: {width: 0.08, height: 0.10}
piles:
  - {name: wide, shape: polygon, x: 0.04, depth: 0.02, vertices: [[-0.05, 0], [0.05, 0], [0.05, 0.02], [-0.05, 0.02]]}
