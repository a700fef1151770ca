# expect 2: piles.0.width: the pile is 0.5 m wide, wider than the container (0.4 m)
piles:
  - {name: wide, width: 0.5}
