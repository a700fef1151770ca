piles:
  - name: "flat"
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
wall_s: 635.988889538
steps_per_s: 1779.9053075004445
fines_kg: 0.6755113549670885
escaped_discs: 3
escaped_kg: 0.21205750411731106
steps: 1132000
time_step_s: 2e-06
max_overlap_fraction: 2.6575963204238535
deep_overlaps_max: 3
force_balance_error_mean: 0.15598297783187884
force_balance_error_max: 1.122101234472578
profile_s: {solve: 494.6837913809831, gather: 99.39726959500626, break: 31.09950690999664, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
