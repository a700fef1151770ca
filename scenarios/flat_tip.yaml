# Paper section 5: a flat closed-tip pile, 3 cm wide, driven 45 cm into the compacted bed.
# Make the bed first: crushbox run scenarios/paper_bed.yaml
name: flat_tip
sample: {bed: beds/paper.bed}
piles:
  - {name: flat, shape: flat, width: 0.03, x: 0.20, depth: 0.45}
