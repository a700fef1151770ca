# crushbox 0.1.0
# physics revision 2
# command: crushbox run /work/main/scenarios/paper_bed.yaml --out /work/main/runs/paper_shapes/beds/seed=3 --quiet --set solver.threads=1 --set seed=3 --set preparation.save_bed='/work/main/runs/paper_shapes/beds/seed=3/bed.bed'
# time_step auto = 0.0001 s (rigid squeeze of a disc of radius 0.003 m)
name: "paper_bed"
seed: 3
gravity: [0, -9.81]
solver:
  method: "box2d"
  time_step: auto
  safety: 0.2
  velocity_iterations: 8
  position_iterations: 3
  continuous: false
  length_unit: 0.001
  damping: 0
  viscous_damping: 0.2
  min_inertial_radius: 0
  multirate_levels: 0
  multirate_by_contact: true
  threads: 1
  threads_from: 50000
  max_overlap: 1
material:
  density: 2500
  thickness: 1
  friction: 0.7
  normal_stiffness: 1.0e+08
  shear_stiffness: 1.0e+08
breakage:
  enabled: true
  max_coordination: 3
  strength_at_1mm: 3.0e+06
  size_exponent: -1
  min_fragment_radius: 0.0002
  min_crush_radius: 0
  orientation: "split"
  every: 1
  judge_sub_steps: false
  load_window: 1
container:
  width: 0.4
  height: 0.8
  friction: 0.7
  normal_stiffness: 1.0e+09
  shear_stiffness: 1.0e+09
sample:
  generate:
    count: 6500
    radius: 0.003
    radius_spread: 0
    pattern: "lattice"
preparation:
  damping: 0.7
  settle:
    max_time: 3
    speed_tolerance: 0.001
    balance_tolerance: 0.005
  compact:
    enabled: true
    force_fraction: 0.9
    wall_speed: 0.05
    frictionless: true
    restore_friction: "after_unload"
  save_bed: "/work/main/runs/paper_shapes/beds/seed=3/bed.bed"
piles:
  []
output:
  directory: ""
  series_every: 0.001
  frames_at: [0.1, 0.2, 0.3, 0.45]
  frames_every: 0
  final_average: 0.03
  images: true
  vtk: true
  checkpoint_every: 60
  checkpoint_steps: 1000
