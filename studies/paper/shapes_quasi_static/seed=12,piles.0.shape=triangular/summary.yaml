piles:
  - name: "flat"
    final_tip_N: 14191.538476581989
    final_outer_shaft_N: 1015.3622409033319
    final_inner_shaft_N: 0
    final_total_N: 15206.900717485321
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7390
    crushed: 164
    max_generation: 4
    generation_counts: [6425, 536, 313, 114, 2]
    ground_heave_m: 0.049937168186475756
    speed_m_s: 0.2
    inertial_number: 0.00260491213661126
wall_s: 631.126679646
steps_per_s: 1797.3174587330875
fines_kg: 0.9607946629663591
escaped_discs: 2
escaped_kg: 0.1413716694115407
steps: 1134335
time_step_s: 2e-06
max_overlap_fraction: 2.0173182933208484
deep_overlaps_max: 2
force_balance_error_mean: 0.15202963441940928
force_balance_error_max: 0.9035915486661954
profile_s: {solve: 489.30220563800077, gather: 100.42987413800542, break: 30.43962641699666, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
