# A fragment born inside a pile goes to the fines (docs/breakage.md, "Pressed into a pile"), through
# the binary: one disc of radius 0.5 mm on the floor, no gravity, right under the 1 mm wall of an open
# pile (inner width 1 cm at x = 1 cm: its right wall spans x = 15-16 mm) that squeezes it at 0.025 m/s.
# The pile is soft (3e7 N/m: 2.31e7 in series with the disc's 1e8), so at the crushing force 9,425 N it
# has pressed 0.41 mm into the disc, past 2R/3: the upper R/3 and the two upper R/6 fragments would lie
# wholly inside the wall; the floor (9.09e7 in series) has pressed 0.10 mm, under 2R/3.
name: pressed_into_wall
solver: {method: soft}
gravity: [0, 0]
container: {width: 0.03, height: 0.03}
sample:
  discs: [[0.0155, 0.0005, 0.0005]]
preparation:
  settle: {max_time: 0}
  compact: {enabled: false}
breakage: {min_fragment_radius: 0}
piles:
  - name: press
    shape: open
    width: 0.01
    wall_thickness: 0.001
    x: 0.01
    start_gap: 0.00002
    speed: 0.025
    depth: 0.0006
    normal_stiffness: 3.0e+7
output:
  series_every: 0.00001
  images: false
  vtk: false
