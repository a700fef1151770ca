# expect 2: solver.time_step: 6.4e-05 s / 2^2 levels is above the critical step sqrt(m / k) = 1.31e-05 s of the lightest disc (radius 0.002 m)
solver: {method: soft, time_step: 6.4e-5, multirate_levels: 2}
container: {width: 0.03, height: 0.06}
sample:
  generate: {count: 40, radius: 0.002}
piles: []
