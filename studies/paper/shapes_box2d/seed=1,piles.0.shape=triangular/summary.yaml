piles:
  - name: "flat"
    final_tip_N: 11253.6643534366
    final_outer_shaft_N: 3059.54026672526
    final_inner_shaft_N: 0
    final_total_N: 14313.20462016186
    depth_m: 0.45
    steps: 361600
    particles_start: 6500
    particles_end: 13017
    crushed: 4033
    max_generation: 3
    generation_counts: [5984, 3096, 2908, 1029]
    ground_heave_m: 0.0432622039794921
    speed_m_s: 0.8
    inertial_number: 0.007360868007504091
wall_s: 6576.737956543
steps_per_s: 54.98166452568708
fines_kg: 9.905779794311076
escaped_discs: 0
escaped_kg: 0
steps: 361600
time_step_s: 1.5625e-06
max_overlap_fraction: 0.07332777976989746
deep_overlaps_max: 0
force_balance_error_mean: 0.08731400551537706
force_balance_error_max: 0.4763191998404717
profile_s: {solve: 5806.273054056994, gather: 693.9296984859772, break: 24.265121657999806, rebuild: 2.212633809999998}
threaded_steps: 0
unsettled_stages: []
