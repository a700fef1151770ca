# A sweep of four tiny drives (two shapes on two beds) for the sweep tests: tiny_bed.yaml is made
# once per seed, tiny_from_bed.yaml drives each shape into it.
sweep: tiny
scenario: tiny_from_bed.yaml
bed: {scenario: tiny_bed.yaml, per: [seed]}
grid:
  seed: [1, 2]
  piles.0.shape: [flat, triangular]
group_by: [piles.0.shape]
figures: [final_total_N, crushed]
