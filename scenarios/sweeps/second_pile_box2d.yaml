# The paper's second pile with the box2d method on 4 beds (seeds), driven from the end of the flat
# pile's drive in the shapes sweep (paper_shapes.yaml) of the same bed, as PFC's `restore`
# (scenarios/second_pile_after_flat.yaml): the first pile is not driven again (2 to 3 hours a bed).
# Such a drive differs from second_pile.yaml's run of both piles only by one cold start of Box2D's
# solver at the switch, as a checkpoint step gives (docs/sweeps.md, "Going on from another sweep's
# runs"). Beds 3 to 6: those whose flat drives' final.bed carries the figures of the drive. The runs
# are kept in the study studies/paper/second_pile_box2d. After the flat drives of these beds:
#   crushbox sweep scenarios/sweeps/second_pile_box2d.yaml --jobs 1
sweep: second_pile_box2d
scenario: ../second_pile_after_flat.yaml
bed:
  sweep: paper_shapes.yaml
  run: {piles.0.shape: flat}
  per: [seed]
grid:
  seed: [3, 4, 5, 6]
figures: [second.tip_ratio, second.outer_shaft_ratio, second.total_ratio, second.depth_m, final_tip_N, final_outer_shaft_N,
          final_total_N, crushed, second.final_tip_N, second.final_outer_shaft_N, second.final_total_N, second.crushed]
study: ../../studies/paper/second_pile_box2d
