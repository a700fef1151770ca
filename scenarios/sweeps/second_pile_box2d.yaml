# The paper's second pile with the box2d method (scenarios/second_pile.yaml) on 4 beds (seeds); as
# second_pile_soft.yaml. The runs are kept in the study studies/paper/second_pile_box2d.
#   crushbox sweep scenarios/sweeps/second_pile_box2d.yaml --jobs 1
sweep: second_pile_box2d
scenario: ../second_pile.yaml
bed:
  scenario: ../paper_bed.yaml
  per: [seed]
grid:
  seed: [1, 2, 3, 4]
figures: [second.tip_ratio, second.outer_shaft_ratio, second.total_ratio, second.depth_m, final_tip_N, final_outer_shaft_N,
          final_total_N, crushed, second.final_tip_N, second.final_outer_shaft_N, second.final_total_N, second.crushed]
study: ../../studies/paper/second_pile_box2d
