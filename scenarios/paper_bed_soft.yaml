# The paper's sample (scenarios/paper_bed.yaml) prepared with the soft method, the paper's own
# contact law: PFC2D linear contacts, discs kn = ks = 1e8 N/m, walls 1e9, friction 0.7, local damping
# 0.7 (preparation.damping's default) and no dashpot. Its overlaps keep the stress that compaction locks in, so the unloaded bed
# still presses on the walls (docs/reproduction.md gives the walls' forces before and after).
name: paper_bed_soft
solver: {method: soft, viscous_damping: 0}
sample:
  generate: {count: 6500, radius: 0.003}
preparation:
  settle: {max_time: 3.0, speed_tolerance: 1.0e-3}
  compact: {enabled: true, force_fraction: 0.9, wall_speed: 0.05, frictionless: true}
  save_bed: beds/paper_soft.bed
piles: []
