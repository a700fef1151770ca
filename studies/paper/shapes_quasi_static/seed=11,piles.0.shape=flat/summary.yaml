piles:
  - name: "flat"
    final_tip_N: 16709.71299898477
    final_outer_shaft_N: 1895.8478785229318
    final_inner_shaft_N: 0
    final_total_N: 18605.5608775077
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 8350
    crushed: 407
    max_generation: 4
    generation_counts: [6372, 897, 777, 288, 16]
    ground_heave_m: 0.046703954813982484
    speed_m_s: 0.2
    inertial_number: 0.002158874172980675
wall_s: 634.402830378
steps_per_s: 1784.3552168982503
fines_kg: 1.7360420399155732
escaped_discs: 1
escaped_kg: 0.001963495408493621
steps: 1132000
time_step_s: 2e-06
max_overlap_fraction: 2.8625567369138256
deep_overlaps_max: 6
force_balance_error_mean: 0.1469053042874216
force_balance_error_max: 0.7985754546792926
profile_s: {solve: 494.2083031110151, gather: 100.41790862800288, break: 29.168453666997802, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
