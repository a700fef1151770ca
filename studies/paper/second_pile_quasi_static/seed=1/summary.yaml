piles:
  - name: "first"
    final_tip_N: 8873.70830917312
    final_outer_shaft_N: 2039.9612432125452
    final_inner_shaft_N: 0
    final_total_N: 10913.669552385665
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7507
    crushed: 201
    max_generation: 4
    generation_counts: [6420, 578, 387, 117, 5]
    ground_heave_m: 0.04754965455300397
    speed_m_s: 0.2
    inertial_number: 0.003249640208671177
  - name: "second"
    final_tip_N: 40701.307138456636
    final_outer_shaft_N: 13980.38066186982
    final_inner_shaft_N: 0
    final_total_N: 54681.68780032646
    depth_m: 0.503158218
    steps: 1262896
    particles_start: 7507
    particles_end: 9805
    crushed: 518
    max_generation: 4
    generation_counts: [6259, 1718, 1305, 488, 35]
    ground_heave_m: 0.08770907950709395
    speed_m_s: 0.2
    tip_ratio: 4.586730340953625
    outer_shaft_ratio: 6.853257976535583
    total_ratio: 5.010385144781423
    inertial_number: 0.0012116906778052597
wall_s: 1698.616941383
steps_per_s: 1412.2642613271232
fines_kg: 3.24722825205394
escaped_discs: 0
escaped_kg: 0
steps: 2398896
time_step_s: 2e-06
max_overlap_fraction: 4.280205165022442
deep_overlaps_max: 8
force_balance_error_mean: 0.1305930744182082
force_balance_error_max: 0.9470498473526943
profile_s: {solve: 1282.650715284069, gather: 282.7639310260413, break: 95.78524137800592, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
