# a study of crushbox sweep second_pile_box2d (docs/sweeps.md); crushbox gather reads it
sweep: second_pile_box2d
scenario: ../../../scenarios/second_pile_after_flat.yaml
bed:
  sweep: ../../../scenarios/sweeps/paper_shapes.yaml
  run: {piles.0.shape: flat}
  per: [seed]
grid:
  seed: [3, 4, 5, 6]
group_by: []
figures: [second.tip_ratio, second.outer_shaft_ratio, second.total_ratio, second.depth_m, final_tip_N, final_outer_shaft_N, final_total_N, crushed, second.final_tip_N, second.final_outer_shaft_N, second.final_total_N, second.crushed]
