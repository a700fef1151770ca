piles:
  - name: "flat"
    final_tip_N: 12567.754758566422
    final_outer_shaft_N: 18094.503738619253
    final_inner_shaft_N: 19621.40272892276
    final_total_N: 50283.66122610844
    depth_m: 0.45
    steps: 452001
    particles_start: 6500
    particles_end: 12289
    crushed: 1539
    max_generation: 5
    generation_counts: [6218, 1788, 2955, 1240, 79, 9]
    ground_heave_m: 0.01264345013406254
    speed_m_s: 0.5
    inertial_number: 0.004320108163789559
wall_s: 984.243409362
steps_per_s: 461.2690272361485
fines_kg: 4.2408371313275
escaped_discs: 0
escaped_kg: 0
steps: 454001
time_step_s: 2e-06
max_overlap_fraction: 2.893063256982563
deep_overlaps_max: 6
force_balance_error_mean: 0.3024607092175962
force_balance_error_max: 2.357889387244322
profile_s: {solve: 853.2308648940244, gather: 98.56079674199876, break: 21.43127189999971, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
