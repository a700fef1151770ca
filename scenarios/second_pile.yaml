# Paper section 6: the flat pile driven 45 cm, then a second flat pile 3 widths (9 cm) to its
# right, driven until its tip reaches the first pile's tip (the paper: 52.4 cm below its ground).
name: second_pile
# dt 1.25e-5 s, not the default 1e-4: Box2D's rigid contacts stiffen as m / dt^2, and at 1e-4 the
# light fragments under this pile overlap past solver.max_overlap before 45 cm (README, limitations).
solver: {method: box2d, time_step: 1.25e-5}
sample: {bed: beds/paper.bed}
# the pile: 1e-5 m per step at 1.25e-5 s, 0.8 m/s, a dynamic drive (docs/pile-speed.md)
piles:
  - {name: first, shape: flat, width: 0.03, x: 0.20, depth: 0.45, advance_per_step: 1.0e-5}
  - {name: second, shape: flat, width: 0.03, x: 0.29, to_tip_of: first, advance_per_step: 1.0e-5}
