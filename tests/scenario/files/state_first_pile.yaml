# The first pile of state_two_piles.yaml alone: its final.bed is where state_second_pile.yaml starts.
name: state_first_pile
gravity: [0.0, -100.0]
solver: {method: soft, time_step: 1.0e-6}
breakage: {strength_at_1mm: 1.0e6}
container: {width: 0.04, height: 0.05}
sample:
  generate: {count: 120, radius: 0.0015}
preparation:
  settle: {max_time: 0.03}
  compact: {enabled: false}
piles:
  - {name: first, shape: flat, width: 0.008, x: 0.012, depth: 0.014, speed: 0.4}
output:
  series_every: 0.0005
  final_average: 0.002
  images: false
  vtk: false
