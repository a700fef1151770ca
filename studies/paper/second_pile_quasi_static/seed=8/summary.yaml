piles:
  - name: "first"
    final_tip_N: 12301.49729703804
    final_outer_shaft_N: 1499.6429205051613
    final_inner_shaft_N: 0
    final_total_N: 13801.140217543201
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7739
    crushed: 233
    max_generation: 4
    generation_counts: [6388, 746, 446, 151, 8]
    ground_heave_m: 0.038779335077712584
    speed_m_s: 0.2
    inertial_number: 0.0026873094953886556
  - name: "second"
    final_tip_N: 31131.272701868922
    final_outer_shaft_N: 11704.3531818476
    final_inner_shaft_N: 0
    final_total_N: 42835.62588371652
    depth_m: 0.543589884
    steps: 1363975
    particles_start: 7739
    particles_end: 9547
    crushed: 374
    max_generation: 4
    generation_counts: [6256, 1689, 1163, 416, 23]
    ground_heave_m: 0.09852626270306908
    speed_m_s: 0.2
    tip_ratio: 2.5306897160693373
    outer_shaft_ratio: 7.804760067753287
    total_ratio: 3.103774413455084
    inertial_number: 0.0014168039429041856
wall_s: 1755.576263051
steps_per_s: 1421.7411413744383
fines_kg: 3.1094305684978276
escaped_discs: 12
escaped_kg: 0.7072946793707021
steps: 2495975
time_step_s: 2e-06
max_overlap_fraction: 2.82923281809454
deep_overlaps_max: 2
force_balance_error_mean: 0.1282176123581811
force_balance_error_max: 1.616673692864177
profile_s: {solve: 1332.451599598016, gather: 297.4113157759974, break: 96.43752300300832, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
