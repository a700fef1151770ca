piles:
  - name: "flat"
    final_tip_N: 9997.750012671784
    final_outer_shaft_N: 1437.260969466563
    final_inner_shaft_N: 0
    final_total_N: 11435.010982138347
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 6958
    crushed: 76
    max_generation: 4
    generation_counts: [6456, 335, 115, 50, 2]
    ground_heave_m: 0.04571874096071726
    speed_m_s: 0.2
    inertial_number: 0.0032707471972417963
wall_s: 608.612542904
steps_per_s: 1859.9682395611703
fines_kg: 0.5603234119423459
escaped_discs: 0
escaped_kg: 0
steps: 1132000
time_step_s: 2e-06
max_overlap_fraction: 1.7397420885580566
deep_overlaps_max: 1
force_balance_error_mean: 0.1681278013509619
force_balance_error_max: 0.852611410737081
profile_s: {solve: 473.3111285169652, gather: 95.29862119901297, break: 30.00776188999715, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
