# expect 2: piles.0.speed: give speed or advance_per_step, not both
solver: {time_step: 1.0e-5}
piles:
  - {name: a, speed: 0.1, advance_per_step: 1.0e-6}
