# The paper's second pile (scenarios/second_pile.yaml) driven quasi-statically with the soft method at
# crushbox's defaults, as scenarios/quasi_static/flat_tip.yaml: a normal dashpot of 0.2 of critical and
# no local damping, both piles at the default 0.2 m/s, fragments kept to the paper's fifth generation,
# those under 0.9 mm moving with a 0.9 mm disc's inertia at the fixed 2e-6 s step. The flat pile is
# driven 45 cm, then a second flat pile 3 widths (9 cm) to its right until its tip reaches the first's.
name: second_pile_quasi_static
solver: {method: soft, time_step: 2.0e-6, min_inertial_radius: 9.0e-4}
breakage: {min_fragment_radius: 9.0e-5}
sample: {bed: ../beds/paper_soft.bed}
piles:
  - {name: first, shape: flat, width: 0.03, x: 0.20, depth: 0.45}
  - {name: second, shape: flat, width: 0.03, x: 0.29, to_tip_of: first}
