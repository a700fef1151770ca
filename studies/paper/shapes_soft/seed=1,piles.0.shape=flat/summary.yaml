piles:
  - name: "flat"
    final_tip_N: 85590.02355276926
    final_outer_shaft_N: 16694.303517003544
    final_inner_shaft_N: 0
    final_total_N: 102284.3270697728
    depth_m: 0.45
    steps: 452001
    particles_start: 6500
    particles_end: 20092
    crushed: 5067
    max_generation: 5
    generation_counts: [5947, 3116, 6767, 3669, 571, 22]
    ground_heave_m: 0.056859330927037766
    speed_m_s: 0.5
    inertial_number: 0.0011411691434238945
wall_s: 3705.625270232
steps_per_s: 123.32628549119008
fines_kg: 9.067635985592917
steps: 457001
time_step_s: 2e-06
max_overlap_fraction: 3.466263028384444
deep_overlaps_max: 29
force_balance_error_mean: 0.26102771295710403
force_balance_error_max: 0.8989762958889226
profile_s: {solve: 3504.6451355820495, gather: 113.49210464499976, break: 44.07134731399902, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
