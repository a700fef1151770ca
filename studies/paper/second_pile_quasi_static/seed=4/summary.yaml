piles:
  - name: "first"
    final_tip_N: 18635.372086039657
    final_outer_shaft_N: 2009.1530862983843
    final_inner_shaft_N: 0
    final_total_N: 20644.525172338042
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7266
    crushed: 138
    max_generation: 4
    generation_counts: [6435, 474, 252, 100, 5]
    ground_heave_m: 0.046118322587253124
    speed_m_s: 0.2
    inertial_number: 0.0023067047805829734
  - name: "second"
    final_tip_N: 38924.33250369818
    final_outer_shaft_N: 14312.536278440477
    final_inner_shaft_N: 0
    final_total_N: 53236.868782138656
    depth_m: 0.743979634
    steps: 1864950
    particles_start: 7266
    particles_end: 9285
    crushed: 425
    max_generation: 4
    generation_counts: [6292, 1489, 1059, 408, 37]
    ground_heave_m: 0.10891890580200558
    speed_m_s: 0.2
    tip_ratio: 2.0887338510862157
    outer_shaft_ratio: 7.123666372685196
    total_ratio: 2.57874028769001
    inertial_number: 0.0012967615734495775
wall_s: 1935.706892855
steps_per_s: 1548.2457654421835
fines_kg: 2.7746833871619763
escaped_discs: 2
escaped_kg: 0.07264933011426397
steps: 2996950
time_step_s: 2e-06
max_overlap_fraction: 2.1852552849082416
deep_overlaps_max: 7
force_balance_error_mean: 0.10826118021257852
force_balance_error_max: 1.356483672392152
profile_s: {solve: 1468.510971640927, gather: 331.59153176097163, break: 107.17150389602183, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
