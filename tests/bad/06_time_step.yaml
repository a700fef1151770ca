# expect 2: solver.time_step: -1e-05 is not allowed (a number of seconds > 0, or auto)
solver: {time_step: -1.0e-5}
