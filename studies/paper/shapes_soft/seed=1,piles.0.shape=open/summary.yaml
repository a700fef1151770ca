piles:
  - name: "flat"
    final_tip_N: 18931.582242472177
    final_outer_shaft_N: 22241.52703535912
    final_inner_shaft_N: 23525.51516076865
    final_total_N: 64698.624438599945
    depth_m: 0.45
    steps: 452001
    particles_start: 6500
    particles_end: 12476
    crushed: 1764
    max_generation: 5
    generation_counts: [6219, 1729, 3136, 1298, 89, 5]
    ground_heave_m: 0.012622703982858363
    speed_m_s: 0.5
    inertial_number: 0.0034703599902375522
wall_s: 1630.155916384
steps_per_s: 280.3418957701398
fines_kg: 4.32000569040996
steps: 457001
time_step_s: 2e-06
max_overlap_fraction: 3.3172346815528626
deep_overlaps_max: 8
force_balance_error_mean: 0.3125992932290777
force_balance_error_max: 2.356793910880624
profile_s: {solve: 1452.2008271850023, gather: 126.47054127000068, break: 26.156104014998686, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
