piles:
  - name: "flat"
    final_tip_N: 11774.550546312192
    final_outer_shaft_N: 1678.8249142722175
    final_inner_shaft_N: 0
    final_total_N: 13453.37546058441
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7222
    crushed: 120
    max_generation: 4
    generation_counts: [6430, 536, 163, 89, 4]
    ground_heave_m: 0.047911675447709134
    speed_m_s: 0.2
    inertial_number: 0.002920969676891642
wall_s: 639.527286975
steps_per_s: 1770.0573893483474
fines_kg: 0.8795444351406609
escaped_discs: 0
escaped_kg: 0
steps: 1132000
time_step_s: 2e-06
max_overlap_fraction: 2.776097785167975
deep_overlaps_max: 2
force_balance_error_mean: 0.16892178054793514
force_balance_error_max: 0.8077757318614018
profile_s: {solve: 495.4501169859742, gather: 100.19407464101073, break: 32.85508133399878, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
