# The paper's central claim (Table 1: the flat pile meets more resistance and crushes more than the
# open one, the open more than the triangular) with the soft method driven quasi-statically at
# crushbox's defaults (scenarios/quasi_static/flat_tip.yaml: a dashpot and no local damping, 0.2 m/s,
# where the resistance no longer depends on the speed; docs/pile-speed.md), on 12 soft beds
# (paper_bed_soft.yaml, one per seed); beds 1-8 are paper_shapes_soft.yaml's, so that each bed's
# quasi-static and dynamic drives can be set side by side. 12 rather than 8 because at 8 flat against
# open, the closest claim, looked 11 beds from resolved; at 12 it is level, some 100 beds from it
# (docs/reproduction.md, the claims' table), more than this grid could hold. About 11 minutes a
# drive on one core (10 to 12.5: the wall times in docs/reproduction.md).
#   crushbox sweep scenarios/sweeps/paper_shapes_quasi_static.yaml --jobs 1
sweep: paper_shapes_quasi_static
scenario: ../quasi_static/flat_tip.yaml
bed:
  scenario: ../paper_bed_soft.yaml
  per: [seed]
grid:
  seed: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
  piles.0.shape: [flat, open, triangular]
group_by: [piles.0.shape]
figures: [final_total_N, final_tip_N, final_outer_shaft_N, final_inner_shaft_N, crushed]
study: ../../studies/paper/shapes_quasi_static
