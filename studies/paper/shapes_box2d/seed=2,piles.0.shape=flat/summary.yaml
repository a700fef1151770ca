piles:
  - name: "flat"
    final_tip_N: 16185.389284550132
    final_outer_shaft_N: 3636.8613615567474
    final_inner_shaft_N: 0
    final_total_N: 19822.25064610688
    depth_m: 0.45
    steps: 361600
    particles_start: 6500
    particles_end: 16278
    crushed: 3206
    max_generation: 3
    generation_counts: [5350, 8548, 1812, 568]
    ground_heave_m: 0.0334116882324218
    speed_m_s: 0.8
    inertial_number: 0.005433221313843334
wall_s: 8368.553534685
steps_per_s: 43.2093788372486
fines_kg: 15.786666708906877
escaped_discs: 0
escaped_kg: 0
steps: 361600
time_step_s: 1.5625e-06
max_overlap_fraction: 0.07829856872558594
deep_overlaps_max: 0
force_balance_error_mean: 0.12406049429385546
force_balance_error_max: 1.4570790075389493
profile_s: {solve: 7158.371798905954, gather: 1085.7957495409971, break: 48.69111704800012, rebuild: 4.088158830999998}
threaded_steps: 0
unsettled_stages: []
