piles:
  - name: "flat"
    final_tip_N: 2963.242830159844
    final_outer_shaft_N: 1361.5798624129282
    final_inner_shaft_N: 9242.548088946312
    final_total_N: 13567.370781519085
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 8067
    crushed: 319
    max_generation: 4
    generation_counts: [6382, 852, 591, 226, 16]
    ground_heave_m: 0.02789243107312145
    speed_m_s: 0.2
    inertial_number: 0.005119840147635342
wall_s: 708.158251506
steps_per_s: 1601.8100439946495
fines_kg: 1.5758020280523506
escaped_discs: 0
escaped_kg: 0
steps: 1134335
time_step_s: 2e-06
max_overlap_fraction: 2.2096061037857853
deep_overlaps_max: 3
force_balance_error_mean: 0.1498688543595998
force_balance_error_max: 0.8553547690413978
profile_s: {solve: 521.247536123004, gather: 139.08499241099668, break: 33.74769141699615, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
