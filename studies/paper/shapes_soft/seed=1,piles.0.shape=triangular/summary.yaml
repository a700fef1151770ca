piles:
  - name: "flat"
    final_tip_N: 76685.36644285922
    final_outer_shaft_N: 19032.2283897602
    final_inner_shaft_N: 0
    final_total_N: 95717.59483261942
    depth_m: 0.45
    steps: 452001
    particles_start: 6500
    particles_end: 18295
    crushed: 4005
    max_generation: 5
    generation_counts: [5981, 3062, 6004, 2854, 367, 27]
    ground_heave_m: 0.05549133805520756
    speed_m_s: 0.5
    inertial_number: 0.0013049418576095886
wall_s: 1623.605982583
steps_per_s: 281.47284803235056
fines_kg: 8.218156342922669
escaped_discs: 0
escaped_kg: 0
steps: 457001
time_step_s: 2e-06
max_overlap_fraction: 3.436170695153453
deep_overlaps_max: 20
force_balance_error_mean: 0.3628687574008231
force_balance_error_max: 1.1149308435797958
profile_s: {solve: 1490.781503619019, gather: 83.51418197900144, break: 33.04282703599988, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
