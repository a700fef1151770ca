# A drive into a saved bed (the bed tests point sample.bed at the file tiny_bed.yaml wrote).
name: tiny_from_bed
solver: {method: box2d, time_step: 5.0e-5}
breakage: {strength_at_1mm: 6.0e5}
container: {width: 0.08, height: 0.12}
sample: {bed: tiny.bed}
piles:
  - {name: p, shape: flat, width: 0.016, x: 0.04, depth: 0.015, advance_per_step: 1.0e-5}
output: {series_every: 0.002, images: false, vtk: false}
