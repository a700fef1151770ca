# expect 2: piles.0.vertices: polygon has 2 vertices
piles:
  - name: p
    shape: polygon
    vertices: [[-0.01, 0], [0.01, 0]]
