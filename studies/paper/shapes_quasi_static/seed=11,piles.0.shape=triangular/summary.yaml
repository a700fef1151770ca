piles:
  - name: "flat"
    final_tip_N: 13361.727273631452
    final_outer_shaft_N: 1141.305440236927
    final_inner_shaft_N: 0
    final_total_N: 14503.032713868379
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7458
    crushed: 182
    max_generation: 4
    generation_counts: [6419, 601, 319, 113, 6]
    ground_heave_m: 0.052479801446840835
    speed_m_s: 0.2
    inertial_number: 0.0026649107740780035
wall_s: 608.382788744
steps_per_s: 1860.6706516747497
fines_kg: 1.0468400011067809
escaped_discs: 0
escaped_kg: 0
steps: 1132000
time_step_s: 2e-06
max_overlap_fraction: 4.433149720305064
deep_overlaps_max: 3
force_balance_error_mean: 0.13528287629197167
force_balance_error_max: 0.6974976746737567
profile_s: {solve: 474.8829931780191, gather: 97.36565258200342, break: 26.13294436399754, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
