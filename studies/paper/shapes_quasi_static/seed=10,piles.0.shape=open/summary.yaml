piles:
  - name: "flat"
    final_tip_N: 3703.6400590204084
    final_outer_shaft_N: 3337.261053366309
    final_inner_shaft_N: 20181.59886072649
    final_total_N: 27222.49997311321
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 8399
    crushed: 393
    max_generation: 4
    generation_counts: [6376, 864, 859, 292, 8]
    ground_heave_m: 0.02340885102286927
    speed_m_s: 0.2
    inertial_number: 0.004414310668479901
wall_s: 741.651678194
steps_per_s: 1638.1665891440155
fines_kg: 1.696141873960257
escaped_discs: 0
escaped_kg: 0
steps: 1214949
time_step_s: 2e-06
max_overlap_fraction: 2.7539675399735857
deep_overlaps_max: 5
force_balance_error_mean: 0.1675813052346117
force_balance_error_max: 1.2340161108731007
profile_s: {solve: 553.3754433000013, gather: 140.76865920200072, break: 32.934959892998236, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
