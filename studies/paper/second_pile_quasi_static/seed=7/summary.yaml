piles:
  - name: "first"
    final_tip_N: 11774.550546312192
    final_outer_shaft_N: 1678.8249142722175
    final_inner_shaft_N: 0
    final_total_N: 13453.37546058441
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7222
    crushed: 120
    max_generation: 4
    generation_counts: [6430, 536, 163, 89, 4]
    ground_heave_m: 0.047911675447709134
    speed_m_s: 0.2
    inertial_number: 0.002920969676891642
  - name: "second"
    final_tip_N: 58137.04956318
    final_outer_shaft_N: 19062.77005752989
    final_inner_shaft_N: 0
    final_total_N: 77199.8196207099
    depth_m: 0.503518332
    steps: 1263796
    particles_start: 7222
    particles_end: 10413
    crushed: 697
    max_generation: 4
    generation_counts: [6227, 1945, 1508, 674, 59]
    ground_heave_m: 0.09819115127729794
    speed_m_s: 0.2
    tip_ratio: 4.937517515807737
    outer_shaft_ratio: 11.354829139996255
    total_ratio: 5.738323430197076
    inertial_number: 0.0009636134548788888
wall_s: 1579.692929841
steps_per_s: 1516.6213349078816
fines_kg: 3.6988549216487834
escaped_discs: 0
escaped_kg: 0
steps: 2395796
time_step_s: 2e-06
max_overlap_fraction: 2.776097785167975
deep_overlaps_max: 6
force_balance_error_mean: 0.12791849550382045
force_balance_error_max: 0.8077757318614018
profile_s: {solve: 1206.2994904989703, gather: 260.16685997305615, break: 86.81495942200412, rebuild: 0.008766032}
threaded_steps: 0
unsettled_stages: []
