piles:
  - name: "flat"
    final_tip_N: 7740.88395166526
    final_outer_shaft_N: 1777.2030461175916
    final_inner_shaft_N: 18328.43030304281
    final_total_N: 27846.51730082566
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 8654
    crushed: 456
    max_generation: 4
    generation_counts: [6358, 994, 887, 403, 12]
    ground_heave_m: 0.0160969966368405
    speed_m_s: 0.2
    inertial_number: 0.0029774131459191725
wall_s: 923.361850062
steps_per_s: 1225.9549167252153
fines_kg: 1.9519492676694434
escaped_discs: 2
escaped_kg: 0.003926990816987242
steps: 1132000
time_step_s: 2e-06
max_overlap_fraction: 3.495248629764984
deep_overlaps_max: 5
force_balance_error_mean: 0.12185164379658431
force_balance_error_max: 0.7597485075464022
profile_s: {solve: 677.677451302025, gather: 177.49229449700942, break: 38.081209649999145, rebuild: 0.008233862}
threaded_steps: 0
unsettled_stages: []
