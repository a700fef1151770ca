piles:
  - name: "flat"
    final_tip_N: 2937.934891765527
    final_outer_shaft_N: 3932.8951906976436
    final_inner_shaft_N: 12487.198977514401
    final_total_N: 19358.029059977573
    depth_m: 0.45
    steps: 361600
    particles_start: 6500
    particles_end: 15925
    crushed: 2941
    max_generation: 3
    generation_counts: [5500, 7228, 2497, 700]
    ground_heave_m: 0.0042803359985351674
    speed_m_s: 0.8
    inertial_number: 0.01240271312250395
wall_s: 7976.406017901
steps_per_s: 45.33370031421187
fines_kg: 14.137016951922076
escaped_discs: 0
escaped_kg: 0
steps: 361600
time_step_s: 1.5625e-06
max_overlap_fraction: 0.07369375228881836
deep_overlaps_max: 0
force_balance_error_mean: 0.1208987679607414
force_balance_error_max: 1.0605350181935322
profile_s: {solve: 6766.508006758027, gather: 1093.1325921439968, break: 43.85727888799961, rebuild: 3.507670261}
threaded_steps: 0
unsettled_stages: []
