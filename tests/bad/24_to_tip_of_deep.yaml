# expect 2: piles.0.depth: 0.35 m is deeper than the container is tall | piles.1.to_tip_of: 0.35 m is deeper than the container is tall (0.3 m) (the depth of the pile it follows)
container: {height: 0.30}
piles:
  - {name: first, x: 0.10, depth: 0.35}
  - {name: second, x: 0.30, to_tip_of: first}
