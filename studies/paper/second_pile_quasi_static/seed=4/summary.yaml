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
    final_tip_N: 41050.495804016115
    final_outer_shaft_N: 13926.981654320774
    final_inner_shaft_N: 0
    final_total_N: 54977.477458336885
    depth_m: 0.501063723
    steps: 1865160
    particles_start: 7266
    particles_end: 9322
    crushed: 458
    max_generation: 5
    generation_counts: [6300, 1423, 1094, 462, 39, 4]
    ground_heave_m: 0.09430766929634982
    speed_m_s: 0.2
    tip_ratio: 2.2028267326504487
    outer_shaft_ratio: 6.931767295034502
    total_ratio: 2.663053618302743
    inertial_number: 0.0012567751199802745
wall_s: 2751.197574209
steps_per_s: 1089.4019492081434
fines_kg: 2.7042926070324427
escaped_discs: 2
escaped_kg: 0.07264933011426397
steps: 2997160
time_step_s: 2e-06
max_overlap_fraction: 2.5616330558962366
deep_overlaps_max: 5
force_balance_error_mean: 0.10631887881644109
force_balance_error_max: 1.356483672392152
profile_s: {solve: 2088.6568470619204, gather: 457.95860064199223, break: 149.94431846201886, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
