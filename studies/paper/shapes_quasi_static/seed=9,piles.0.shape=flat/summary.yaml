piles:
  - name: "flat"
    final_tip_N: 10634.431317086794
    final_outer_shaft_N: 1514.7526525162932
    final_inner_shaft_N: 0
    final_total_N: 12149.183969603087
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7322
    crushed: 152
    max_generation: 3
    generation_counts: [6435, 471, 313, 103]
    ground_heave_m: 0.04715820989815389
    speed_m_s: 0.2
    inertial_number: 0.003032318417089578
wall_s: 626.60445456
steps_per_s: 1806.562324544736
fines_kg: 0.8553325368974998
escaped_discs: 4
escaped_kg: 0.002617993877991494
steps: 1132000
time_step_s: 2e-06
max_overlap_fraction: 2.0514447468421837
deep_overlaps_max: 2
force_balance_error_mean: 0.17150371158817918
force_balance_error_max: 1.0263522142602344
profile_s: {solve: 487.0693938439883, gather: 98.18445057100891, break: 30.533225481998027, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
