# Paper section 6: the flat pile driven 45 cm, then a second flat pile 3 widths (9 cm) to its
# right, driven until its tip reaches the first pile's tip (the paper: 52.4 cm below its ground).
name: second_pile
sample: {bed: beds/paper.bed}
piles:
  - {name: first, shape: flat, width: 0.03, x: 0.20, depth: 0.45}
  - {name: second, shape: flat, width: 0.03, x: 0.29, to_tip_of: first}
