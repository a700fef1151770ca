piles:
  - name: "flat"
    final_tip_N: 2180.4084607205145
    final_outer_shaft_N: 2732.9842368237646
    final_inner_shaft_N: 10550.444750307954
    final_total_N: 15463.837447852233
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7252
    crushed: 130
    max_generation: 4
    generation_counts: [6437, 465, 276, 69, 5]
    ground_heave_m: 0.026302177736849286
    speed_m_s: 0.2
    inertial_number: 0.006541137102932094
wall_s: 726.827661182
steps_per_s: 1557.4531081537134
fines_kg: 0.8152861693164754
escaped_discs: 0
escaped_kg: 0
steps: 1132000
time_step_s: 2e-06
max_overlap_fraction: 2.0264619568164224
deep_overlaps_max: 2
force_balance_error_mean: 0.16579204857545043
force_balance_error_max: 1.001839128313963
profile_s: {solve: 542.9715688349899, gather: 133.08149067901212, break: 35.20238973699857, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
