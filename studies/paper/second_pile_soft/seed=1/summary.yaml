piles:
  - name: "first"
    final_tip_N: 85590.02355276926
    final_outer_shaft_N: 16694.303517003544
    final_inner_shaft_N: 0
    final_total_N: 102284.3270697728
    depth_m: 0.45
    steps: 452001
    particles_start: 6500
    particles_end: 20092
    crushed: 5067
    max_generation: 5
    generation_counts: [5947, 3116, 6767, 3669, 571, 22]
    ground_heave_m: 0.056859330927037766
    speed_m_s: 0.5
    inertial_number: 0.0011411691434238945
  - name: "second"
    final_tip_N: 90748.4024976287
    final_outer_shaft_N: 44530.96956396855
    final_inner_shaft_N: 0
    final_total_N: 135279.37206159724
    depth_m: 0.513231301
    steps: 515232
    particles_start: 20092
    particles_end: 33528
    crushed: 4858
    max_generation: 5
    generation_counts: [5479, 5557, 13551, 7721, 1174, 46]
    ground_heave_m: 0.05672891747836961
    speed_m_s: 0.5
    tip_ratio: 1.0602684603968957
    outer_shaft_ratio: 2.667435003719245
    total_ratio: 1.3225816304126146
    inertial_number: 0.0007643023230905767
wall_s: 16587.275020054
steps_per_s: 58.613183830651586
fines_kg: 17.25397822980464
steps: 972233
time_step_s: 2e-06
max_overlap_fraction: 3.466263028384444
deep_overlaps_max: 38
force_balance_error_mean: 0.1942681654894788
force_balance_error_max: 1.237057895040416
profile_s: {solve: 15785.380760279055, gather: 436.0014703719855, break: 169.28195293900333, rebuild: 0.030797993}
threaded_steps: 0
unsettled_stages: []
