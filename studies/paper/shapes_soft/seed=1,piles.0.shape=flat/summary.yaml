piles:
  - name: "flat"
    final_tip_N: 89870.19629706953
    final_outer_shaft_N: 16372.228590955483
    final_inner_shaft_N: 0
    final_total_N: 106242.42488802501
    depth_m: 0.45
    steps: 452001
    particles_start: 6500
    particles_end: 19511
    crushed: 4619
    max_generation: 5
    generation_counts: [5934, 3302, 6567, 3200, 444, 64]
    ground_heave_m: 0.051832344469281644
    speed_m_s: 0.5
    inertial_number: 0.0011455328255628667
wall_s: 5336.69024922
steps_per_s: 85.63378773328552
fines_kg: 9.028407930479075
steps: 457001
time_step_s: 2e-06
max_overlap_fraction: 3.1433245496546425
deep_overlaps_max: 29
force_balance_error_mean: 0.24470966178491654
force_balance_error_max: 0.8989762958889226
profile_s: {solve: 5132.840928456996, gather: 95.87146663599935, break: 49.59878431699795, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
