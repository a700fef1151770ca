# The flat paper pile (3 cm wide, driven 45 cm) in the 26,000-disc bed of paper_bed_26k.yaml (run that
# first): ten 3 mm grain diameters across the pile, twenty of its 1.5 mm discs. The soft method (the
# faster one), with the soft paper scenarios' choices (scenarios/soft/README.md) carried over:
# - min_fragment_radius 7.5e-4 m keeps the R/2 fragments of a 1.5 mm disc. The overlap a contact takes
#   at the crushing force (0.19 mm between discs) does not shrink with the grains, so the limit does
#   not halve with them: with 4.5e-4 m (R/3 fragments of 0.5 mm kept) the pile stopped unhealthy at
#   19.9 cm, a 1.5 mm disc overlapping a fragment by 108 % of the fragment's radius;
# - time_step 1e-6 s, half the 3 mm scenarios' 2e-6 s (the discs are half the size).
# The pile advances 2e-6 m per step (2 m/s at this time step); the README ("A paper drive's speed",
# 26,000 discs) gives how that compares with the 6,500-disc drive at the same pile speed.
name: flat_tip_26k
solver: {method: soft, time_step: 1.0e-6}
breakage: {min_fragment_radius: 7.5e-4}
sample: {bed: beds/paper_26k.bed}
piles:
  - {name: flat, shape: flat, width: 0.03, x: 0.20, depth: 0.45, advance_per_step: 2.0e-6}
