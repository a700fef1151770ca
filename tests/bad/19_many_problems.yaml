# expect 2: material.density | container.width | piles.0.shape: 'round' is not allowed (one of: flat open triangular polygon)
material: {density: 0}
container: {width: -1}
piles:
  - {name: r, shape: round}
