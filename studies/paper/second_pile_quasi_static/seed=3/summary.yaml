piles:
  - name: "first"
    final_tip_N: 16658.901475031504
    final_outer_shaft_N: 1670.71695704375
    final_inner_shaft_N: 0
    final_total_N: 18329.618432075255
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7882
    crushed: 272
    max_generation: 4
    generation_counts: [6396, 759, 471, 247, 9]
    ground_heave_m: 0.04454133968495877
    speed_m_s: 0.2
    inertial_number: 0.0022741918718322774
  - name: "second"
    final_tip_N: 32240.76453374343
    final_outer_shaft_N: 8857.351848316704
    final_inner_shaft_N: 0
    final_total_N: 41098.116382060136
    depth_m: 0.5217219
    steps: 1309305
    particles_start: 7882
    particles_end: 10295
    crushed: 595
    max_generation: 4
    generation_counts: [6253, 1727, 1531, 744, 40]
    ground_heave_m: 0.09507413022380251
    speed_m_s: 0.2
    tip_ratio: 1.935347572711571
    outer_shaft_ratio: 5.301527473564011
    total_ratio: 2.242169772074577
    inertial_number: 0.001302675883752426
wall_s: 1725.37091041
steps_per_s: 1442.695008349535
fines_kg: 3.414976058281977
escaped_discs: 0
escaped_kg: 0
steps: 2489184
time_step_s: 2e-06
max_overlap_fraction: 2.7872768164936508
deep_overlaps_max: 6
force_balance_error_mean: 0.11252278990367098
force_balance_error_max: 0.8756473627199658
profile_s: {solve: 1314.687182036979, gather: 289.8053168370194, break: 92.09323939100385, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
