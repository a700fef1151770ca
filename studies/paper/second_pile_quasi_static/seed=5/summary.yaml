piles:
  - name: "first"
    final_tip_N: 20510.71671809092
    final_outer_shaft_N: 1588.7041802825138
    final_inner_shaft_N: 0
    final_total_N: 22099.420898373435
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 8365
    crushed: 387
    max_generation: 4
    generation_counts: [6356, 1016, 693, 283, 17]
    ground_heave_m: 0.04321437322999433
    speed_m_s: 0.2
    inertial_number: 0.0019485953425520397
  - name: "second"
    final_tip_N: 40669.98671761433
    final_outer_shaft_N: 10000.685083544917
    final_inner_shaft_N: 0
    final_total_N: 50670.671801159246
    depth_m: 0.51597203
    steps: 2307431
    particles_start: 8365
    particles_end: 10796
    crushed: 505
    max_generation: 5
    generation_counts: [6202, 2090, 1718, 741, 43, 2]
    ground_heave_m: 0.0953240260213335
    speed_m_s: 0.2
    tip_ratio: 1.9828652151264161
    outer_shaft_ratio: 6.2948692447995755
    total_ratio: 2.2928506603939436
    inertial_number: 0.0011178320453697338
wall_s: 2749.402757303
steps_per_s: 1253.5406065355078
fines_kg: 4.0231371345454
escaped_discs: 18
escaped_kg: 0.240176697621664
steps: 3446488
time_step_s: 2e-06
max_overlap_fraction: 3.0615242862468173
deep_overlaps_max: 5
force_balance_error_mean: 0.08908212941182776
force_balance_error_max: 0.8688337917099758
profile_s: {solve: 2084.415138636963, gather: 463.55522338503204, break: 161.42100172702143, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
