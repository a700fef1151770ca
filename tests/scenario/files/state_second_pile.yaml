# The second pile of state_two_piles.yaml, driven from the end state of state_first_pile.yaml:
# the test gives sample.bed (--set sample.bed=RUN/final.bed). The bed holds the first pile where it
# stopped; to_tip_of names it. No preparation: a run's end state goes on as it was.
name: state_second_pile
gravity: [0.0, -100.0]
solver: {method: soft, time_step: 1.0e-6}
breakage: {strength_at_1mm: 1.0e6}
container: {width: 0.04, height: 0.05}
sample: {bed: not_given.bed}
piles:
  - {name: second, shape: flat, width: 0.008, x: 0.027, to_tip_of: first, speed: 0.4}
output:
  series_every: 0.0005
  final_average: 0.002
  images: false
  vtk: false
