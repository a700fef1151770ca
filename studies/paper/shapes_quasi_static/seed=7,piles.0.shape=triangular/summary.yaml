piles:
  - name: "flat"
    final_tip_N: 10321.233244782876
    final_outer_shaft_N: 1950.6861573720444
    final_inner_shaft_N: 0
    final_total_N: 12271.91940215492
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 6998
    crushed: 84
    max_generation: 4
    generation_counts: [6451, 374, 128, 43, 2]
    ground_heave_m: 0.044395910110864856
    speed_m_s: 0.2
    inertial_number: 0.0032035894892035125
wall_s: 634.330663243
steps_per_s: 1784.558221121895
fines_kg: 0.6116530604298182
escaped_discs: 0
escaped_kg: 0
steps: 1132000
time_step_s: 2e-06
max_overlap_fraction: 2.5459262561883653
deep_overlaps_max: 1
force_balance_error_mean: 0.16307073476910453
force_balance_error_max: 0.7344351220853298
profile_s: {solve: 491.7256295119847, gather: 100.51240680300863, break: 31.201820936997226, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
