piles:
  - name: "flat"
    final_tip_N: 12666.155086103918
    final_outer_shaft_N: 1726.9876930952817
    final_inner_shaft_N: 0
    final_total_N: 14393.1427791992
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7230
    crushed: 122
    max_generation: 3
    generation_counts: [6430, 531, 205, 64]
    ground_heave_m: 0.05175920954578406
    speed_m_s: 0.2
    inertial_number: 0.002813660938613755
wall_s: 634.726630223
steps_per_s: 1783.4449447981908
fines_kg: 0.8858030767552342
escaped_discs: 0
escaped_kg: 0
steps: 1132000
time_step_s: 2e-06
max_overlap_fraction: 2.1485551050738474
deep_overlaps_max: 1
force_balance_error_mean: 0.16852693610028294
force_balance_error_max: 0.9046727752168194
profile_s: {solve: 491.1471037129915, gather: 100.90008689800739, break: 31.815896791997947, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
