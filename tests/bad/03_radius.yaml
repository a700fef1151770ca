# expect 2: sample.generate.radius: -0.001 is not allowed (a number > 0)
sample:
  generate: {count: 10, radius: -0.001}
