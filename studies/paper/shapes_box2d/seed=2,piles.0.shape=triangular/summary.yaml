piles:
  - name: "flat"
    final_tip_N: 13343.843206963456
    final_outer_shaft_N: 1935.448008090307
    final_inner_shaft_N: 0
    final_total_N: 15279.291215053763
    depth_m: 0.45
    steps: 361600
    particles_start: 6500
    particles_end: 12834
    crushed: 3692
    max_generation: 3
    generation_counts: [5956, 3425, 2553, 900]
    ground_heave_m: 0.03751114196777339
    speed_m_s: 0.8
    inertial_number: 0.0068709225049528155
wall_s: 6069.756861417
steps_per_s: 59.57405020595562
fines_kg: 9.813154625492459
escaped_discs: 0
escaped_kg: 0
steps: 361600
time_step_s: 1.5625e-06
max_overlap_fraction: 0.1911008358001709
deep_overlaps_max: 0
force_balance_error_mean: 0.09652393595769389
force_balance_error_max: 0.7156039242105765
profile_s: {solve: 5368.951652640961, gather: 625.6024834309965, break: 27.06298477900003, rebuild: 2.291695807999998}
threaded_steps: 0
unsettled_stages: []
