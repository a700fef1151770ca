piles:
  - name: "flat"
    final_tip_N: 15119.945830801402
    final_outer_shaft_N: 2256.495337929591
    final_inner_shaft_N: 0
    final_total_N: 17376.44116873099
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7251
    crushed: 133
    max_generation: 4
    generation_counts: [6437, 467, 257, 81, 9]
    ground_heave_m: 0.04344549885562077
    speed_m_s: 0.2
    inertial_number: 0.002565618549689848
wall_s: 721.905174125
steps_per_s: 1634.3960983935274
fines_kg: 0.8146862123861022
escaped_discs: 0
escaped_kg: 0
steps: 1179879
time_step_s: 2e-06
max_overlap_fraction: 2.670656594926954
deep_overlaps_max: 2
force_balance_error_mean: 0.13005971008023695
force_balance_error_max: 0.8887765579446535
profile_s: {solve: 561.9959992519964, gather: 114.8259631310094, break: 31.183691338997573, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
