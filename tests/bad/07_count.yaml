# expect 2: sample.generate.count: 0 is not allowed (an integer >= 1)
sample:
  generate: {count: 0}
