# expect 2: sample.discs.1: disc at (0.399, 0.1) of radius 0.003 is outside the container
sample:
  discs: [[0.1, 0.1, 0.003], [0.399, 0.1, 0.003]]
