piles:
  - name: "flat"
    final_tip_N: 3645.282344757747
    final_outer_shaft_N: 1792.696112206563
    final_inner_shaft_N: 12760.206678988974
    final_total_N: 18198.185135953285
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7405
    crushed: 163
    max_generation: 4
    generation_counts: [6419, 607, 270, 103, 6]
    ground_heave_m: 0.025338576460708362
    speed_m_s: 0.2
    inertial_number: 0.004972117876857396
wall_s: 664.64692089
steps_per_s: 1703.1599250985585
fines_kg: 1.0273747318102329
escaped_discs: 6
escaped_kg: 0.00370882466048795
steps: 1132000
time_step_s: 2e-06
max_overlap_fraction: 2.5529418662036
deep_overlaps_max: 2
force_balance_error_mean: 0.16158193439386756
force_balance_error_max: 0.8067402837933094
profile_s: {solve: 497.91808985000574, gather: 121.22372289000803, break: 32.27068168499812, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
