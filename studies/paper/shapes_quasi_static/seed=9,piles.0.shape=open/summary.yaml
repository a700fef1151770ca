piles:
  - name: "flat"
    final_tip_N: 5776.700863522285
    final_outer_shaft_N: 2254.003599573616
    final_inner_shaft_N: 5112.383657199782
    final_total_N: 13143.088120295683
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7351
    crushed: 159
    max_generation: 3
    generation_counts: [6424, 560, 307, 60]
    ground_heave_m: 0.02952168662488064
    speed_m_s: 0.2
    inertial_number: 0.00397497257111765
wall_s: 667.283851398
steps_per_s: 1696.429484436633
fines_kg: 0.9740421968026769
escaped_discs: 0
escaped_kg: 0
steps: 1132000
time_step_s: 2e-06
max_overlap_fraction: 2.5489893854618946
deep_overlaps_max: 2
force_balance_error_mean: 0.16088945381500208
force_balance_error_max: 1.1846056198489974
profile_s: {solve: 500.61708753997846, gather: 122.73738528200779, break: 31.204727128999, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
