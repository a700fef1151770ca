piles:
  - name: "flat"
    final_tip_N: 21386.430087569915
    final_outer_shaft_N: 18307.52148051954
    final_inner_shaft_N: 26448.695005393667
    final_total_N: 66142.64657348313
    depth_m: 0.45
    steps: 452001
    particles_start: 6500
    particles_end: 12544
    crushed: 1742
    max_generation: 5
    generation_counts: [6216, 1759, 3175, 1311, 78, 5]
    ground_heave_m: 0.011032022067177683
    speed_m_s: 0.5
    inertial_number: 0.003252473331706482
wall_s: 1027.815542366
steps_per_s: 444.6332840501688
fines_kg: 4.371261101802495
escaped_discs: 2
escaped_kg: 0.00031512889272119837
steps: 457001
time_step_s: 2e-06
max_overlap_fraction: 3.4396983522835693
deep_overlaps_max: 7
force_balance_error_mean: 0.28876519540636714
force_balance_error_max: 1.9628350098831555
profile_s: {solve: 893.7224299449879, gather: 101.0060426030017, break: 22.14569234899914, rebuild: 0.009632401}
threaded_steps: 0
unsettled_stages: []
