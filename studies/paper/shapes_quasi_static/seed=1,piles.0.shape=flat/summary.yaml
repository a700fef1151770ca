piles:
  - name: "flat"
    final_tip_N: 8873.70830917312
    final_outer_shaft_N: 2039.9612432125452
    final_inner_shaft_N: 0
    final_total_N: 10913.669552385665
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7507
    crushed: 201
    max_generation: 4
    generation_counts: [6420, 578, 387, 117, 5]
    ground_heave_m: 0.04754965455300397
    speed_m_s: 0.2
    inertial_number: 0.003249640208671177
wall_s: 646.155442525
steps_per_s: 1758.0908946008726
fines_kg: 1.0509722802168626
escaped_discs: 0
escaped_kg: 0
steps: 1136000
time_step_s: 2e-06
max_overlap_fraction: 2.791501660168985
deep_overlaps_max: 3
force_balance_error_mean: 0.17793391052160765
force_balance_error_max: 0.9470498473526943
profile_s: {solve: 501.43245124399783, gather: 100.42744114100908, break: 32.95260410099676, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
