# Beyond the paper: its bed with a pile-to-grain ratio of 10 (pile studies recommend 10-20; the paper
# used 5 because the 26,000 discs cost too much). 26,000 discs of 1.5 mm in the same 40 x 80 cm box,
# settled and compacted as scenarios/paper_bed_soft.yaml, with the soft method (the faster one; the
# time step auto follows the smaller discs: 1.97e-6 s). The crushing force of a 1.5 mm disc equals that
# of a 3 mm one (strength ~ 1/r), so the compaction target is the same 9.42 kN x 0.9.
# docs/performance.md ("A paper drive's speed") gives what it cost on the development machine.
name: paper_bed_26k
solver: {method: soft, viscous_damping: 0}
sample:
  generate: {count: 26000, radius: 0.0015}
preparation:
  settle: {max_time: 3.0, speed_tolerance: 1.0e-3}
  compact: {enabled: true, force_fraction: 0.9, wall_speed: 0.05, frictionless: true}
  save_bed: beds/paper_26k.bed
piles: []
