# expect 2: piles.0: expected a mapping of keys
piles:
  - flat
