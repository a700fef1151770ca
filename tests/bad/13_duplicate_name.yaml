# expect 2: piles.1.name: 'same' is used by an earlier pile
piles:
  - {name: same}
  - {name: same, x: 0.29}
