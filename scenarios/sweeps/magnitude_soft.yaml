# The magnitude question: the paper's 52.5 kN on the flat pile depends on
# choices it does not state. Each is a key here, swept together with the soft method on the paper's
# bed and flat pile (scenarios/soft/flat_tip.yaml):
#   preparation.compact.restore_friction  friction back before the compaction wall is unloaded (the
#                                         bed keeps what friction locks in) or after (the default)
#   sample.generate.pattern               the bed's order: a jittered lattice or random placement
#   sample.generate.radius_spread         equal discs, or radii uniform in 3 mm x [0.8, 1.2]
#   solver.damping                        PFC local damping of the drive (the beds keep 0.7)
#   piles.0.advance_per_step              1e-6 m per step (0.5 m/s at 2e-6 s) or 1e-5 (5 m/s)
# The first three make the bed (8 beds), the last two change only the drive: 32 drives.
# Hours on one machine; on a cluster:
#   crushbox sweep scenarios/sweeps/magnitude_soft.yaml --slurm --slurm-option=--time=04:00:00
sweep: magnitude_soft
scenario: ../soft/flat_tip.yaml
bed:
  scenario: ../paper_bed_soft.yaml
  per: [preparation.compact.restore_friction, sample.generate.pattern, sample.generate.radius_spread]
grid:
  preparation.compact.restore_friction: [after_unload, before_unload]
  sample.generate.pattern: [lattice, random]
  sample.generate.radius_spread: [0.0, 0.2]
  solver.damping: [0.7, 0.3]
  piles.0.advance_per_step: [1.0e-6, 1.0e-5]
group_by: [preparation.compact.restore_friction, sample.generate.pattern, sample.generate.radius_spread, solver.damping, piles.0.advance_per_step]
figures: [final_total_N, final_tip_N, final_outer_shaft_N, crushed]
