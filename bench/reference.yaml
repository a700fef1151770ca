# The reference scene of the speed/accuracy benchmark (bench/speed_accuracy.cpp): a flat 2 cm pile driven
# 4 cm into a compacted bed of bench/reference_bed.yaml (900 discs of 3 mm, 16 x 30 cm; one bed per seed
# and method). The benchmark runs it over a grid of solver settings with --set (the method, its time step,
# the advance per step = pile speed x time step, the bed); this file holds what every setting shares.
# A 3 mm grain crushes at 1.88 kN here (strength_at_1mm 6e5 Pa, as in bench/reference_bed.yaml); no
# fragment below 0.5 mm is made (fragments of 3 mm: 1.5, 1 and 0.5 mm; of 1.5 mm: 0.75 and 0.5 mm), which
# bounds the soft method's time step without density scaling (bench/speed_accuracy_grid.hpp).
name: reference
breakage: {strength_at_1mm: 6.0e5, min_fragment_radius: 5.0e-4}
container: {width: 0.16, height: 0.30}
sample: {bed: results/beds/box2d_seed1.bed}   # the bench gives each run its bed
piles:
  - name: pile
    shape: flat
    width: 0.02
    x: 0.08
    depth: 0.04
    advance_per_step: 1.0e-5
output:
  frames_at: []
  final_average: 0.02             # m of advance: the final forces are the mean over the last 2 cm
  images: false
  vtk: false
