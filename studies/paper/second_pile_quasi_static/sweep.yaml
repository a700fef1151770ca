# a study of crushbox sweep second_pile_quasi_static (docs/sweeps.md); crushbox gather reads it
sweep: second_pile_quasi_static
scenario: ../../../scenarios/quasi_static/second_pile.yaml
bed:
  scenario: ../../../scenarios/paper_bed_soft.yaml
  per: [seed]
grid:
  seed: [1, 2, 3, 4, 5, 6, 7, 8]
group_by: []
figures: [second.tip_ratio, second.outer_shaft_ratio, second.total_ratio, second.depth_m, final_tip_N, final_outer_shaft_N, final_total_N, crushed, second.final_tip_N, second.final_outer_shaft_N, second.final_total_N, second.crushed]
