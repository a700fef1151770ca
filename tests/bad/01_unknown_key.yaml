# expect 2: 01_unknown_key.yaml:3:3: solver.time_stp: unknown key | did you mean 'time_step'
solver:
  time_stp: 1.0e-4
