# The paper's central claim with the paper's own contact law (solver.method soft): the flat pile
# meets more resistance than the open one, the open more than the triangular (Table 1). As
# paper_shapes.yaml, with the soft method's paper settings (scenarios/soft/README.md): 8 beds (seeds)
# made once each by paper_bed_soft.yaml, each driven into by the three piles, 45 cm each.
# Hours on one machine (8 soft beds of 6,500 discs, 24 soft drives); minutes on a cluster:
#   crushbox sweep scenarios/sweeps/paper_shapes_soft.yaml --slurm --slurm-option=--time=12:00:00
# or locally (one run per core): crushbox sweep scenarios/sweeps/paper_shapes_soft.yaml
# Then runs/paper_shapes_soft/groups.csv and sweep.md hold mean ± standard error per shape.
sweep: paper_shapes_soft
scenario: ../soft/flat_tip.yaml
bed:
  scenario: ../paper_bed_soft.yaml
  per: [seed]
grid:
  seed: [1, 2, 3, 4, 5, 6, 7, 8]
  piles.0.shape: [flat, open, triangular]
group_by: [piles.0.shape]
figures: [final_total_N, final_tip_N, final_outer_shaft_N, final_inner_shaft_N, crushed]
study: ../../studies/paper/shapes_soft
