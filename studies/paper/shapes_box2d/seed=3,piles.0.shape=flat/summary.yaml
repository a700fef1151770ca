piles:
  - name: "flat"
    final_tip_N: 5954.819544219448
    final_outer_shaft_N: 1915.343141736576
    final_inner_shaft_N: 0
    final_total_N: 7870.162685956024
    depth_m: 0.45
    steps: 361600
    particles_start: 6500
    particles_end: 14116
    crushed: 5554
    max_generation: 3
    generation_counts: [5798, 4416, 2816, 1086]
    ground_heave_m: 0.04131859436035146
    speed_m_s: 0.8
    inertial_number: 0.009580773172535816
wall_s: 6056.588860357
steps_per_s: 59.7035737999039
fines_kg: 13.1606552246638
escaped_discs: 0
escaped_kg: 0
steps: 361600
time_step_s: 1.5625e-06
max_overlap_fraction: 0.06101799011230469
deep_overlaps_max: 0
force_balance_error_mean: 0.09852633903838581
force_balance_error_max: 0.9799111226773359
profile_s: {solve: 5263.791005878097, gather: 702.1619635749869, break: 36.71342369299955, rebuild: 2.9949900650000005}
threaded_steps: 0
unsettled_stages: []
