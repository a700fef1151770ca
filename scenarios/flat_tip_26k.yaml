# The flat paper pile (scenarios/flat_tip.yaml: 3 cm wide, 45 cm, box2d at the paper scenarios' time
# step) in the 26,000-disc bed of paper_bed_26k.yaml (run that first): ten grains across the pile.
name: flat_tip_26k
solver: {time_step: 1.25e-5}
sample: {bed: beds/paper_26k.bed}
piles:
  - {name: flat, shape: flat, width: 0.03, x: 0.20, depth: 0.45}
