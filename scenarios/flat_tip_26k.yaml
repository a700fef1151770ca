# The flat paper pile (3 cm wide, driven 45 cm) in the 26,000-disc bed of paper_bed_26k.yaml (run that
# first): ten 3 mm grain diameters across the pile, twenty of its 1.5 mm discs. The soft method (the
# faster one), with the soft paper scenarios' choices halved with the grain size (scenarios/soft):
# fragments under 0.45 mm become fines (R/2 and R/3 of a 1.5 mm disc are kept), and the time step is
# 1e-6 s, 0.34 of the critical step of the smallest fragment kept, as 2e-6 s is for the 3 mm bed.
# The pile advances 2e-6 m per step (2 m/s at this time step); see the README, "A paper drive's speed",
# for how far that setting is from the slower ones.
name: flat_tip_26k
solver: {method: soft, time_step: 1.0e-6}
breakage: {min_fragment_radius: 4.5e-4}
sample: {bed: beds/paper_26k.bed}
piles:
  - {name: flat, shape: flat, width: 0.03, x: 0.20, depth: 0.45, advance_per_step: 2.0e-6}
