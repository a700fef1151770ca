piles:
  - name: "flat"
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
wall_s: 728.380485483
steps_per_s: 1619.866297238324
fines_kg: 1.3849119437651087
escaped_discs: 0
escaped_kg: 0
steps: 1179879
time_step_s: 2e-06
max_overlap_fraction: 2.6844340314753663
deep_overlaps_max: 2
force_balance_error_mean: 0.14886398915268295
force_balance_error_max: 0.8756473627199658
profile_s: {solve: 560.9240388619996, gather: 117.1035394730049, break: 35.0351847499991, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
