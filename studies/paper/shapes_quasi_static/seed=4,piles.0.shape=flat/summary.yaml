piles:
  - name: "flat"
    final_tip_N: 18635.372086039657
    final_outer_shaft_N: 2009.1530862983843
    final_inner_shaft_N: 0
    final_total_N: 20644.525172338042
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7266
    crushed: 138
    max_generation: 4
    generation_counts: [6435, 474, 252, 100, 5]
    ground_heave_m: 0.046118322587253124
    speed_m_s: 0.2
    inertial_number: 0.0023067047805829734
wall_s: 640.656960445
steps_per_s: 1766.9362387223787
fines_kg: 0.8353938167404934
escaped_discs: 2
escaped_kg: 0.07264933011426397
steps: 1132000
time_step_s: 2e-06
max_overlap_fraction: 2.0746996924967593
deep_overlaps_max: 2
force_balance_error_mean: 0.16902463417087793
force_balance_error_max: 1.356483672392152
profile_s: {solve: 494.3159034949829, gather: 102.0681492000084, break: 32.34289703599951, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
