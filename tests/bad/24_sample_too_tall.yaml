# expect 2: sample.generate.count: 1513 discs do not fit in the container | at most 1512 discs fit | container.height of 0.201 m
# The quick box (0.12 x 0.20 m) with 2 mm discs: the closest lattice (spacing 4.2 mm, rows 3.637 mm
# apart, 28 + 28 sites a row pair) holds 54 rows = 27 x 56 = 1512 discs (sample_generation.cpp).
name: too_tall
container: {width: 0.12, height: 0.20}
sample:
  generate: {count: 1513, radius: 0.002}
piles:
  - {name: p, shape: flat, width: 0.02, x: 0.06, depth: 0.04}
