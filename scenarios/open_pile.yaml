# Paper section 5: an open pile, 3 cm inside, 1 mm walls, driven 45 cm into the same bed.
name: open_pile
sample: {bed: beds/paper.bed}
piles:
  - {name: open, shape: open, width: 0.03, wall_thickness: 0.001, x: 0.20, depth: 0.45}
