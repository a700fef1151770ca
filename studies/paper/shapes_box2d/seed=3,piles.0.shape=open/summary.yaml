piles:
  - name: "flat"
    final_tip_N: 2057.2538602819495
    final_outer_shaft_N: 3495.0651262448646
    final_inner_shaft_N: 11687.41607591559
    final_total_N: 17239.735062442403
    depth_m: 0.45
    steps: 361600
    particles_start: 6500
    particles_end: 16672
    crushed: 3746
    max_generation: 3
    generation_counts: [5505, 6925, 3186, 1056]
    ground_heave_m: 0.004930110168456903
    speed_m_s: 0.8
    inertial_number: 0.014215844048500216
wall_s: 7658.600211184
steps_per_s: 47.21489437089935
fines_kg: 14.974515920568615
escaped_discs: 0
escaped_kg: 0
steps: 361600
time_step_s: 1.5625e-06
max_overlap_fraction: 0.09989261627197266
deep_overlaps_max: 0
force_balance_error_mean: 0.121052225750934
force_balance_error_max: 1.2215718632764732
profile_s: {solve: 6485.260778451189, gather: 1057.8078588099763, break: 44.48989802399871, rebuild: 3.2282906540000003}
threaded_steps: 0
unsettled_stages: []
