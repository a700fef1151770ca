piles:
  - name: "flat"
    final_tip_N: 4817.005300379127
    final_outer_shaft_N: 1712.588615789815
    final_inner_shaft_N: 16845.030640849713
    final_total_N: 23374.624557018655
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7476
    crushed: 178
    max_generation: 4
    generation_counts: [6412, 657, 305, 100, 2]
    ground_heave_m: 0.02361061823535604
    speed_m_s: 0.2
    inertial_number: 0.00429180970063483
wall_s: 735.56824826
steps_per_s: 1604.0374265624232
fines_kg: 1.1207710573904772
escaped_discs: 0
escaped_kg: 0
steps: 1179879
time_step_s: 2e-06
max_overlap_fraction: 2.501299521217206
deep_overlaps_max: 2
force_balance_error_mean: 0.12039023803093604
force_balance_error_max: 0.639864277713957
profile_s: {solve: 554.0878157809913, gather: 134.1289410230058, break: 32.27535952699856, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
