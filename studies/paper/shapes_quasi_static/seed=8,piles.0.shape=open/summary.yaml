piles:
  - name: "flat"
    final_tip_N: 2692.713282120098
    final_outer_shaft_N: 2373.046070119687
    final_inner_shaft_N: 16198.163449710195
    final_total_N: 21263.92280194998
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7749
    crushed: 229
    max_generation: 4
    generation_counts: [6396, 766, 447, 134, 6]
    ground_heave_m: 0.02818361096746702
    speed_m_s: 0.2
    inertial_number: 0.005564133604163725
wall_s: 708.661749251
steps_per_s: 1597.377029586309
fines_kg: 1.3454306871311283
escaped_discs: 4
escaped_kg: 0.0015271630954950379
steps: 1132000
time_step_s: 2e-06
max_overlap_fraction: 2.649966846455024
deep_overlaps_max: 2
force_balance_error_mean: 0.17295061918963758
force_balance_error_max: 1.1362713337329846
profile_s: {solve: 524.7887254729869, gather: 136.64250101900447, break: 33.25830294499707, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
