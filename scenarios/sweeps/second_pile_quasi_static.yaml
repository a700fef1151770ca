# The paper's second pile (tip x1.78 and shaft x3.33 of the first's, driven 52.4 cm) with the soft
# method driven quasi-statically (scenarios/quasi_static/second_pile.yaml), on the 8 soft beds of
# paper_shapes_quasi_static.yaml. The runs are kept in studies/paper/second_pile_quasi_static.
#   crushbox sweep scenarios/sweeps/second_pile_quasi_static.yaml --jobs 1
sweep: second_pile_quasi_static
scenario: ../quasi_static/second_pile.yaml
bed:
  scenario: ../paper_bed_soft.yaml
  per: [seed]
grid:
  seed: [1, 2, 3, 4, 5, 6, 7, 8]
figures: [second.tip_ratio, second.outer_shaft_ratio, second.total_ratio, second.depth_m, final_tip_N, final_outer_shaft_N,
          final_total_N, crushed, second.final_tip_N, second.final_outer_shaft_N, second.final_total_N, second.crushed]
study: ../../studies/paper/second_pile_quasi_static
