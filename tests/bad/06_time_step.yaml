# expect 2: solver.time_step: -1e-05 is not allowed (a number > 0)
solver: {time_step: -1.0e-5}
