# expect 2: piles.0.advance_per_step: 0 is not allowed (a number > 0)
piles:
  - {name: a, advance_per_step: 0}
