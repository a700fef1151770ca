# Paper section 6: the flat pile driven 45 cm, then a second flat pile 3 widths (9 cm) to its
# right, driven until its tip reaches the first pile's tip (the paper: 52.4 cm below its ground).
name: second_pile
# dt 1.5625e-6 s and 30/10 iterations: where box2d's crush count and resistance stop changing with
# the step (docs/speed-accuracy.md: halving it moves them 3.3 % and 3.7 %); at coarser steps a rigid
# contact's force, and so the crushing, depends on the step. About 2 to 3 minutes per cm on one core
# (docs/reproduction.md gives each run's time).
solver: {method: box2d, time_step: 1.5625e-6, velocity_iterations: 30, position_iterations: 10}
sample: {bed: beds/paper.bed}
# the pile: 1.25e-6 m per step at 1.5625e-6 s, 0.8 m/s, a dynamic drive (docs/pile-speed.md)
piles:
  - {name: first, shape: flat, width: 0.03, x: 0.20, depth: 0.45, advance_per_step: 1.25e-6}
  - {name: second, shape: flat, width: 0.03, x: 0.29, to_tip_of: first, advance_per_step: 1.25e-6}
