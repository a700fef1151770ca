piles:
  - name: "flat"
    final_tip_N: 14475.063675836585
    final_outer_shaft_N: 1759.0349918909958
    final_inner_shaft_N: 0
    final_total_N: 16234.098667727581
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7600
    crushed: 212
    max_generation: 4
    generation_counts: [6415, 618, 417, 143, 7]
    ground_heave_m: 0.047544657695086756
    speed_m_s: 0.2
    inertial_number: 0.0025175114643417916
wall_s: 629.605524893
steps_per_s: 1809.159791273401
fines_kg: 1.1262539971152754
escaped_discs: 0
escaped_kg: 0
steps: 1139057
time_step_s: 2e-06
max_overlap_fraction: 2.3118298884468014
deep_overlaps_max: 2
force_balance_error_mean: 0.1423972462763505
force_balance_error_max: 0.8243667112218189
profile_s: {solve: 489.2461258129972, gather: 99.25047633200582, break: 30.243069444998856, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
