piles:
  - name: "flat"
    final_tip_N: 7464.1434611706745
    final_outer_shaft_N: 1585.8109551892856
    final_inner_shaft_N: 18003.590626576195
    final_total_N: 27053.545042936155
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 8030
    crushed: 286
    max_generation: 4
    generation_counts: [6383, 854, 550, 225, 18]
    ground_heave_m: 0.027905083360408423
    speed_m_s: 0.2
    inertial_number: 0.0032392825439431948
wall_s: 699.457105831
steps_per_s: 1628.4872803554222
fines_kg: 1.5477578291642935
escaped_discs: 2
escaped_kg: 0.003926990816987242
steps: 1139057
time_step_s: 2e-06
max_overlap_fraction: 3.278091455747668
deep_overlaps_max: 4
force_balance_error_mean: 0.12832887178768043
force_balance_error_max: 0.8998285932049035
profile_s: {solve: 520.9757792549985, gather: 131.75076697800884, break: 32.452663182997846, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
