# expect 2: sample.discs.1: overlaps disc 0 by 0.001
sample:
  discs: [[0.1, 0.1, 0.003], [0.105, 0.1, 0.003]]
