piles:
  - name: "flat"
    final_tip_N: 26246.70677534503
    final_outer_shaft_N: 2426.4163050214706
    final_inner_shaft_N: 0
    final_total_N: 28673.1230803665
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 8042
    crushed: 286
    max_generation: 4
    generation_counts: [6375, 911, 583, 167, 6]
    ground_heave_m: 0.05033070586538013
    speed_m_s: 0.2
    inertial_number: 0.0017835323849079573
wall_s: 641.901383194
steps_per_s: 1767.1483964650895
fines_kg: 1.6313222847959128
escaped_discs: 2
escaped_kg: 0.00043633231299858234
steps: 1134335
time_step_s: 2e-06
max_overlap_fraction: 2.8853359001184593
deep_overlaps_max: 2
force_balance_error_mean: 0.14644497525060246
force_balance_error_max: 0.8095490072126492
profile_s: {solve: 499.62225896198663, gather: 99.46534175400816, break: 32.2406511679971, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
