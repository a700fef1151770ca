# Runs that go on from runs (docs/beds-and-resume.md): a small soft bed settles, a first pile is
# driven until discs crush, then a second pile beside it to the first one's tip. The state test
# drives the same first pile alone (state_first_pile.yaml), then the second pile from that run's
# final.bed (state_second_pile.yaml): its series rows must be this run's second-pile rows.
# Gravity is ten times the Earth's so that the discs, placed apart, settle within a few thousand steps.
name: state_two_piles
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
  - {name: second, shape: flat, width: 0.008, x: 0.027, to_tip_of: first, speed: 0.4}
output:
  series_every: 0.0005
  final_average: 0.002
  images: false
  vtk: false
