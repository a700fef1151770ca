# The bed of the speed/accuracy benchmark (bench/speed_accuracy.cpp): 900 discs of 3 mm in a
# 16 x 30 cm box, settled and compacted by the top wall until the largest contact force is half the
# crushing force of these grains (1.88 kN: strength_at_1mm 6e5 Pa, 5x weaker than the paper's, so that
# a drive crushes; at 1e6 Pa it crushed 3); no piles. The bench makes one bed per seed and method
# (--set seed=N, solver.method, preparation.save_bed=results/beds/METHOD_seedN.bed), which
# bench/reference.yaml drives into.
name: reference_bed
breakage: {strength_at_1mm: 6.0e5}
container: {width: 0.16, height: 0.30}
sample:
  generate: {count: 900, radius: 0.003}
preparation:
  settle: {max_time: 1.0}
  compact: {force_fraction: 0.5}
  save_bed: results/beds/box2d_seed1.bed
piles: []
output: {images: false, vtk: false}
