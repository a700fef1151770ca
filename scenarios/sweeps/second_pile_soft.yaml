# The paper's second pile (Figs. 7-12): a flat pile 45 cm, then a second one 9 cm from it to its tip,
# on 8 soft beds (seeds), so that the second pile's higher resistance (paper: tip x1.78, shaft x3.33)
# and its driven length (52.4 cm) come with their standard errors. The runs are kept in the study
# studies/paper/second_pile_soft (docs/sweeps.md, "Studies"); a sweep skips those it holds.
#   crushbox sweep scenarios/sweeps/second_pile_soft.yaml --jobs 1
sweep: second_pile_soft
scenario: ../soft/second_pile.yaml
bed:
  scenario: ../paper_bed_soft.yaml
  per: [seed]
grid:
  seed: [1, 2, 3, 4, 5, 6, 7, 8]
figures: [second.tip_ratio, second.outer_shaft_ratio, second.total_ratio, second.depth_m, final_tip_N, final_outer_shaft_N,
          final_total_N, crushed, second.final_tip_N, second.final_outer_shaft_N, second.final_total_N, second.crushed]
study: ../../studies/paper/second_pile_soft
