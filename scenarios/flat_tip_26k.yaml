# The flat paper pile (3 cm wide, driven 45 cm) in the 26,000-disc bed of paper_bed_26k.yaml (run that
# first): ten 3 mm grain diameters across the pile, twenty of its 1.5 mm discs. The soft method (the
# faster one) with the paper's law as the soft paper scenarios give it (local damping 0.7, no
# dashpot: scenarios/soft/README.md), the law of the measurements docs/performance.md reports
# (made 2026-12-15, before fragments were kept to the fifth generation):
# - min_fragment_radius 7.5e-4 m keeps the R/2 fragments of a 1.5 mm disc. With 4.5e-4 m (R/3
#   fragments of 0.5 mm kept) that build stopped the pile at 19.9 cm on a 1.5 mm disc overlapping a
#   fragment by 108 % of the fragment's radius (soft runs no longer stop on deep overlaps:
#   docs/health.md), which is why the scene keeps its fragments larger than the 3 mm scenes do;
# - time_step 1e-6 s, half the 3 mm scenarios' 2e-6 s (the discs are half the size).
# The pile advances 2e-6 m per step (2 m/s at this time step); docs/performance.md ("A paper drive's
# speed", 26,000 discs) gives how that compares with the 6,500-disc drive at the same pile speed.
name: flat_tip_26k
solver: {method: soft, time_step: 1.0e-6, damping: 0.7, viscous_damping: 0}
breakage: {min_fragment_radius: 7.5e-4}
sample: {bed: beds/paper_26k.bed}
piles:
  - {name: flat, shape: flat, width: 0.03, x: 0.20, depth: 0.45, advance_per_step: 2.0e-6}
