piles:
  - name: "first"
    final_tip_N: 13775.25338099247
    final_outer_shaft_N: 3582.184517400135
    final_inner_shaft_N: 0
    final_total_N: 17357.437898392604
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7183
    crushed: 128
    max_generation: 4
    generation_counts: [6446, 368, 265, 99, 5]
    ground_heave_m: 0.03344277857653921
    speed_m_s: 0.2
    inertial_number: 0.002705732987821438
  - name: "second"
    final_tip_N: 29762.388617282744
    final_outer_shaft_N: 8067.718048678232
    final_inner_shaft_N: 0
    final_total_N: 37830.10666596098
    depth_m: 0.471256995
    steps: 1183143
    particles_start: 7183
    particles_end: 9377
    crushed: 486
    max_generation: 4
    generation_counts: [6297, 1425, 1124, 474, 57]
    ground_heave_m: 0.09866714977564128
    speed_m_s: 0.2
    tip_ratio: 2.1605692319496517
    outer_shaft_ratio: 2.2521782475162926
    total_ratio: 2.1794752709133562
    inertial_number: 0.0014674954878640164
wall_s: 1706.512369977
steps_per_s: 1356.651754028131
fines_kg: 2.717046615691815
escaped_discs: 3
escaped_kg: 0.21205750411731106
steps: 2315143
time_step_s: 2e-06
max_overlap_fraction: 3.1455782348809147
deep_overlaps_max: 5
force_balance_error_mean: 0.12123493327911765
force_balance_error_max: 1.122101234472578
profile_s: {solve: 1302.4310660080782, gather: 275.50978729406074, break: 87.25984414901508, rebuild: 0.015232021000000002}
threaded_steps: 0
unsettled_stages: []
