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
    ground_heave_m: 0.06685748911747802
    speed_m_s: 0.2
    inertial_number: 0.0019485953425520397
  - name: "second"
    final_tip_N: 33245.18555513331
    final_outer_shaft_N: 7909.00399214144
    final_inner_shaft_N: 0
    final_total_N: 41154.18954727475
    depth_m: 0.920574304
    steps: 2306436
    particles_start: 8365
    particles_end: 10089
    crushed: 349
    max_generation: 4
    generation_counts: [6238, 1857, 1384, 572, 38]
    ground_heave_m: 0.06377162911707934
    speed_m_s: 0.2
    tip_ratio: 1.6208690321294474
    outer_shaft_ratio: 4.978273545384018
    total_ratio: 1.8622293197874604
    inertial_number: 0.0013091480146187474
wall_s: 2619.073612955
steps_per_s: 1315.5388160749642
fines_kg: 3.499184407083815
escaped_discs: 17
escaped_kg: 0.23995853146516471
steps: 3445493
time_step_s: 2e-06
max_overlap_fraction: 2.9667513699672665
deep_overlaps_max: 3
force_balance_error_mean: 0.08433460660420176
force_balance_error_max: 0.8688337917099758
profile_s: {solve: 1988.2138875330977, gather: 438.20494166805355, break: 157.30052514399824, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
