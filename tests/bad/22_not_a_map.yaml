# expect 2: piles.0: 'flat' is not allowed (a mapping of keys)
piles:
  - flat
