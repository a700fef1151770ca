# Prepares a small bed and saves it (no piles); the bed tests point save_bed at a temporary file.
name: tiny_bed
solver: {method: box2d}
container: {width: 0.08, height: 0.12}
sample:
  generate: {count: 200, radius: 0.002}
preparation:
  settle: {max_time: 0.3}
  compact: {force_fraction: 0.3}
  save_bed: tiny.bed
piles: []
output: {images: false, vtk: false}
