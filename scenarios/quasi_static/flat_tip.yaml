# The paper's flat pile (scenarios/flat_tip.yaml) driven quasi-statically with the soft method at
# crushbox's defaults: a normal dashpot of 0.2 of critical and no local damping (solver.damping 0,
# viscous_damping 0.2), the pile at the default 0.2 m/s, where the resistance no longer depends on
# the speed (docs/pile-speed.md). Fragments are kept to the paper's fifth generation
# (min_fragment_radius 9e-5 m), those under 0.9 mm moving with a 0.9 mm disc's inertia so that the
# fixed 2e-6 s step stays stable (scenarios/soft/README.md). Beds: scenarios/paper_bed_soft.yaml, as
# the study's (docs/reproduction.md; a box2d bed is settled first: docs/preparation.md).
name: flat_tip_quasi_static
solver: {method: soft, time_step: 2.0e-6, min_inertial_radius: 9.0e-4}
breakage: {min_fragment_radius: 9.0e-5}
sample: {bed: ../beds/paper_soft.bed}
piles:
  - {name: flat, shape: flat, width: 0.03, x: 0.20, depth: 0.45}
