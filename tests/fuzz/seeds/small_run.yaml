# Makes the seeds of the bed and checkpoint fuzz targets (tests/fuzz/README.md): 12 discs, a short drive.
name: fuzz_seeds
solver: {time_step: 5.0e-5}
breakage: {strength_at_1mm: 2.0e5}
container: {width: 0.03, height: 0.05}
sample:
  generate: {count: 12, radius: 0.002}
preparation:
  settle: {max_time: 0.02}
  compact: {enabled: false}
  save_bed: bed/small.bed
piles:
  - {name: p, shape: flat, width: 0.006, x: 0.015, depth: 0.008, advance_per_step: 1.0e-5}
output: {images: false, vtk: false, final_average: 0.0002}
