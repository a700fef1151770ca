# expect 2: 27_key_of_another_shape.yaml:4:74: piles.0.vertices: shape flat does not use this key (it is for shape polygon) | piles.1.width: shape polygon does not use this key (it is for shapes flat, open, triangular)
container: {width: 0.08, height: 0.10}
piles:
  - {name: a, shape: flat, width: 0.016, x: 0.04, depth: 0.02, vertices: [[-0.005, 0], [0.005, 0], [0, 0.01]]}
  - {name: b, shape: polygon, width: 0.02, x: 0.04, depth: 0.02, vertices: [[-0.005, 0], [0.005, 0], [0, 0.01]]}
