piles:
  - name: "flat"
    final_tip_N: 4416.111848851448
    final_outer_shaft_N: 3721.2317411401846
    final_inner_shaft_N: 11821.94192349358
    final_total_N: 19959.28551348521
    depth_m: 0.45
    steps: 361600
    particles_start: 6500
    particles_end: 14563
    crushed: 3859
    max_generation: 3
    generation_counts: [5889, 3722, 3639, 1313]
    ground_heave_m: 0.013651458740234435
    speed_m_s: 0.8
    inertial_number: 0.01044760310465762
wall_s: 7562.783283861
steps_per_s: 47.81308500160984
fines_kg: 11.055719969834215
escaped_discs: 0
escaped_kg: 0
steps: 361600
time_step_s: 1.5625e-06
max_overlap_fraction: 0.21128225326538086
deep_overlaps_max: 0
force_balance_error_mean: 0.10627604924726636
force_balance_error_max: 0.6387255830614185
profile_s: {solve: 6486.652045610071, gather: 969.2865479029886, break: 33.02796852199986, rebuild: 3.0873753460000026}
threaded_steps: 0
unsettled_stages: []
