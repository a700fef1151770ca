# expect 2: piles.1.to_tip_of: 'nobody' names no earlier pile
piles:
  - {name: first}
  - {name: second, x: 0.29, to_tip_of: nobody}
