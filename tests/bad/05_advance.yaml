# expect 2: piles.0.advance_per_step: moves the pile a distance per step, and with solver.time_step: auto the step changes during the run
piles:
  - {name: a, advance_per_step: 1.0e-5}
