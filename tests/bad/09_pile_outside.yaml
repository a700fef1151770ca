# expect 2: piles.0.x: 0.39 puts the pile outside the container (0.015 to 0.385)
piles:
  - {name: edge, x: 0.39}
