# The reference scene of the speed/accuracy benchmark (bench/speed_accuracy.cpp): a flat 2 cm pile driven
# 6 cm into the compacted bed of bench/reference_bed.yaml (900 discs of 3 mm, 16 x 30 cm). The benchmark
# runs it over a grid of solver settings with --set; this file holds the defaults every setting starts from.
# A 3 mm grain crushes at 1.88 kN here (strength_at_1mm 6e5 Pa, as in bench/reference_bed.yaml).
name: reference
breakage: {strength_at_1mm: 6.0e5}
container: {width: 0.16, height: 0.30}
sample: {bed: results/reference.bed}
piles:
  - name: pile
    shape: flat
    width: 0.02
    x: 0.08
    depth: 0.06
    advance_per_step: 1.0e-5
output:
  frames_at: []
  final_average: 0.02             # m of advance: the final forces are the mean over the last 2 cm
  images: false
  vtk: false
