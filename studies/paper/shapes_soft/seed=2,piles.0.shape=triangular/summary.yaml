piles:
  - name: "flat"
    final_tip_N: 86698.3696593828
    final_outer_shaft_N: 14633.459742702777
    final_inner_shaft_N: 0
    final_total_N: 101331.82940208558
    depth_m: 0.45
    steps: 452001
    particles_start: 6500
    particles_end: 17092
    crushed: 3633
    max_generation: 5
    generation_counts: [6025, 2850, 5212, 2658, 315, 32]
    ground_heave_m: 0.05400036927596763
    speed_m_s: 0.5
    inertial_number: 0.0012952812580404815
wall_s: 1604.144304826
steps_per_s: 283.01755561152277
fines_kg: 7.490820583318969
escaped_discs: 0
escaped_kg: 0
steps: 454001
time_step_s: 2e-06
max_overlap_fraction: 5.717390486107708
deep_overlaps_max: 24
force_balance_error_mean: 0.34271670855560254
force_balance_error_max: 1.0031818988036507
profile_s: {solve: 1472.3339694680144, gather: 82.80274894799943, break: 32.95702832199906, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
