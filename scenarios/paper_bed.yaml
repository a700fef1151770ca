# The paper's sample (Lobo-Guerrero & Vallejo 2007, section 4): 6,500 discs of 3 mm in a
# 40 x 80 cm box, settled under gravity, compacted by the top wall with friction off until the
# largest contact force reaches 0.9 of the crushing force (9.42 kN), unloaded, wall removed.
# No piles: it only prepares the bed that flat_tip, open_pile, triangular_tip and second_pile start from.
name: paper_bed
solver: {method: box2d}
sample:
  generate: {count: 6500, radius: 0.003}
preparation:
  settle: {max_time: 3.0, speed_tolerance: 1.0e-3}
  compact: {enabled: true, force_fraction: 0.9, wall_speed: 0.05, frictionless: true}
  save_bed: beds/paper.bed
piles: []
