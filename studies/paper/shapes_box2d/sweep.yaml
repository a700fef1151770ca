# a study of crushbox sweep paper_shapes (docs/sweeps.md); crushbox gather reads it
sweep: paper_shapes
scenario: ../../../scenarios/flat_tip.yaml
bed:
  scenario: ../../../scenarios/paper_bed.yaml
  per: [seed]
grid:
  seed: [1, 2, 3, 4, 5, 6, 7, 8]
  piles.0.shape: [flat, open, triangular]
group_by: [piles.0.shape]
figures: [final_total_N, final_tip_N, final_outer_shaft_N, final_inner_shaft_N, crushed]
