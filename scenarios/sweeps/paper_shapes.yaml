# The paper's central claim (Lobo-Guerrero & Vallejo 2007, Table 1): the flat pile meets more
# resistance than the open one, the open more than the triangular. One bed answers nothing (on two
# beds flat and open swap places), so: 8 beds (seeds) x the three shapes = 24 drives, each bed made
# once by paper_bed.yaml and driven into by the three piles of flat_tip.yaml's settings.
# Days on one machine (8 beds of 6,500 discs, 24 drives of 45 cm at box2d's converged step, hours
# each); hours on a cluster:
#   crushbox sweep scenarios/sweeps/paper_shapes.yaml --slurm --slurm-option=--time=12:00:00
# or locally (one run per core): crushbox sweep scenarios/sweeps/paper_shapes.yaml
# Then runs/paper_shapes/groups.csv and sweep.md hold mean ± standard error per shape.
# To compare the contact methods too, add `solver.method: [box2d, soft]` to the grid and to bed.per
# (a soft bed keeps its overlaps), with a time step that suits both (docs/speed-accuracy.md).
sweep: paper_shapes
scenario: ../flat_tip.yaml
bed:
  scenario: ../paper_bed.yaml
  per: [seed]
grid:
  seed: [1, 2, 3, 4, 5, 6, 7, 8]
  piles.0.shape: [flat, open, triangular]
group_by: [piles.0.shape]
figures: [final_total_N, final_tip_N, final_outer_shaft_N, final_inner_shaft_N, crushed]
study: ../../studies/paper/shapes_box2d
