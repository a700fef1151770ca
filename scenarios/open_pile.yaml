# Paper section 5: an open pile, 3 cm inside, 1 mm walls, driven 45 cm into the same bed.
name: open_pile
# dt 1.5625e-6 s and 30/10 iterations: where box2d's crush count and resistance stop changing with
# the step (docs/speed-accuracy.md: halving it moves them 3.3 % and 3.7 %); at coarser steps a rigid
# contact's force, and so the crushing, depends on the step. About 2 to 3 minutes per cm on one core
# (docs/reproduction.md gives each run's time).
solver: {method: box2d, time_step: 1.5625e-6, velocity_iterations: 30, position_iterations: 10}
sample: {bed: beds/paper.bed}
# the pile: 1.25e-6 m per step at 1.5625e-6 s, 0.8 m/s, a dynamic drive (docs/pile-speed.md)
piles:
  - {name: open, shape: open, width: 0.03, wall_thickness: 0.001, x: 0.20, depth: 0.45, advance_per_step: 1.25e-6}
