piles:
  - name: "flat"
    final_tip_N: 100032.70490710682
    final_outer_shaft_N: 14509.634801331335
    final_inner_shaft_N: 0
    final_total_N: 114542.33970843816
    depth_m: 0.45
    steps: 452001
    particles_start: 6500
    particles_end: 19663
    crushed: 4553
    max_generation: 5
    generation_counts: [5970, 3021, 6543, 3504, 568, 57]
    ground_heave_m: 0.05301039618233361
    speed_m_s: 0.5
    inertial_number: 0.0010737612014608772
wall_s: 2122.719406687
steps_per_s: 213.8770666390499
fines_kg: 8.663090121773612
escaped_discs: 0
escaped_kg: 0
steps: 454001
time_step_s: 2e-06
max_overlap_fraction: 2.961435814408654
deep_overlaps_max: 45
force_balance_error_mean: 0.22380471318464745
force_balance_error_max: 0.9799707538488013
profile_s: {solve: 1961.001197036975, gather: 97.07065574400485, break: 41.51078575400038, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
