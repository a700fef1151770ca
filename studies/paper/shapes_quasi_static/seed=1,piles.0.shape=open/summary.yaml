piles:
  - name: "flat"
    final_tip_N: 1935.3187143788261
    final_outer_shaft_N: 1104.1000516108677
    final_inner_shaft_N: 8529.441782275646
    final_total_N: 11568.86054826534
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7661
    crushed: 227
    max_generation: 4
    generation_counts: [6410, 658, 416, 173, 4]
    ground_heave_m: 0.03319573222273442
    speed_m_s: 0.2
    inertial_number: 0.006620862146768418
wall_s: 680.018961143
steps_per_s: 1670.541653854138
fines_kg: 1.188463167615396
escaped_discs: 0
escaped_kg: 0
steps: 1136000
time_step_s: 2e-06
max_overlap_fraction: 3.6143230802860953
deep_overlaps_max: 4
force_balance_error_mean: 0.1710090657615316
force_balance_error_max: 0.846974791344581
profile_s: {solve: 504.13826540098466, gather: 130.94549643100663, break: 31.364991684998536, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
