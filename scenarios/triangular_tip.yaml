# Paper section 5: a triangular closed tip, 3 cm wide, tip faces 45 degrees from the vertical.
name: triangular_tip
sample: {bed: beds/paper.bed}
piles:
  - {name: triangular, shape: triangular, width: 0.03, tip_angle: 45, x: 0.20, depth: 0.45}
