# expect 2: 25_pile_deeper_than_sample.yaml:9:58: piles.0.depth: 0.09 m is deeper than the sample under the pile | at most 0.083 m
# 200 discs of 2 mm in a box 0.08 m wide: the loosest lattice (6 mm spacing, 13 + 12 sites a row
# pair) needs 16 rows, 0.006 + 15 x 0.005196 = 0.0839 m: no ground above that, however they settle.
name: deep
container: {width: 0.08, height: 0.10}
sample:
  generate: {count: 200, radius: 0.002}
piles:
  - {name: p, shape: flat, width: 0.016, x: 0.04, depth: 0.09}
