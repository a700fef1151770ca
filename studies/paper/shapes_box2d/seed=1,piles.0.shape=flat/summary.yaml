piles:
  - name: "flat"
    final_tip_N: 14879.694398189413
    final_outer_shaft_N: 3609.4881862466564
    final_inner_shaft_N: 0
    final_total_N: 18489.18258443607
    depth_m: 0.45
    steps: 361600
    particles_start: 6500
    particles_end: 14202
    crushed: 5148
    max_generation: 3
    generation_counts: [5844, 4042, 3168, 1148]
    ground_heave_m: 0.04352512207031245
    speed_m_s: 0.8
    inertial_number: 0.006011377729106612
wall_s: 5692.084954295
steps_per_s: 63.5268101062252
fines_kg: 12.433711955822982
escaped_discs: 0
escaped_kg: 0
steps: 361600
time_step_s: 1.5625e-06
max_overlap_fraction: 0.21464776992797852
deep_overlaps_max: 0
force_balance_error_mean: 0.09072636407867508
force_balance_error_max: 0.891963991371043
profile_s: {solve: 4991.756364889985, gather: 623.7550180640079, break: 30.62904818799906, rebuild: 2.5212666419999996}
threaded_steps: 0
unsettled_stages: []
