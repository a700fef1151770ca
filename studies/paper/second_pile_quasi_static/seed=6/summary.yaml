piles:
  - name: "first"
    final_tip_N: 15939.52600038356
    final_outer_shaft_N: 2145.913046302462
    final_inner_shaft_N: 0
    final_total_N: 18085.43904668602
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7654
    crushed: 232
    max_generation: 4
    generation_counts: [6386, 720, 405, 139, 4]
    ground_heave_m: 0.04284485249126402
    speed_m_s: 0.2
    inertial_number: 0.002381814901738227
  - name: "second"
    final_tip_N: 64175.62207140119
    final_outer_shaft_N: 12060.560123091933
    final_inner_shaft_N: 0
    final_total_N: 76236.18219449311
    depth_m: 0.516496606
    steps: 1296242
    particles_start: 7654
    particles_end: 10047
    crushed: 495
    max_generation: 4
    generation_counts: [6210, 1987, 1323, 499, 28]
    ground_heave_m: 0.09331144206933983
    speed_m_s: 0.2
    tip_ratio: 4.026193882418894
    outer_shaft_ratio: 5.6202464232523335
    total_ratio: 4.215334888895752
    inertial_number: 0.0009458661425069332
wall_s: 1704.745192117
steps_per_s: 1424.401729495152
fines_kg: 3.6324892313545205
escaped_discs: 24
escaped_kg: 1.1353912199614364
steps: 2428242
time_step_s: 2e-06
max_overlap_fraction: 5.968403312879189
deep_overlaps_max: 12
force_balance_error_mean: 0.12245182988936235
force_balance_error_max: 1.1627622785469178
profile_s: {solve: 1285.7794662469864, gather: 293.57706665802016, break: 96.7224428930073, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
