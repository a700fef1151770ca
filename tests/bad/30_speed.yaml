# expect 2: piles.0.speed: 0 is not allowed (a number > 0)
piles:
  - {name: a, speed: 0}
