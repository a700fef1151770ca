piles:
  - name: "flat"
    final_tip_N: 3577.9793089981113
    final_outer_shaft_N: 1892.5502245055538
    final_inner_shaft_N: 8119.418210573909
    final_total_N: 13589.947744077574
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7279
    crushed: 133
    max_generation: 4
    generation_counts: [6430, 524, 256, 65, 4]
    ground_heave_m: 0.027173725474404997
    speed_m_s: 0.2
    inertial_number: 0.0050938106915360505
wall_s: 684.013347836
steps_per_s: 1654.9384651356393
fines_kg: 0.8973204317670928
escaped_discs: 0
escaped_kg: 0
steps: 1132000
time_step_s: 2e-06
max_overlap_fraction: 2.1454417633421192
deep_overlaps_max: 1
force_balance_error_mean: 0.1647174390420841
force_balance_error_max: 1.0547165081424874
profile_s: {solve: 511.78262869397616, gather: 126.8420061800081, break: 31.356961374996967, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
