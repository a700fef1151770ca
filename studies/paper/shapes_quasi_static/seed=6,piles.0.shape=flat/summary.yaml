piles:
  - name: "flat"
    final_tip_N: 15939.52600038356
    final_outer_shaft_N: 2145.913046302462
    final_inner_shaft_N: 0
    final_total_N: 18085.43904668602
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7654
    crushed: 232
    max_generation: 4
    generation_counts: [6386, 720, 405, 139, 4]
    ground_heave_m: 0.04284485249126402
    speed_m_s: 0.2
    inertial_number: 0.002381814901738227
wall_s: 723.271014163
steps_per_s: 1565.1118015699808
fines_kg: 1.2765507833874914
escaped_discs: 24
escaped_kg: 1.1353912199614364
steps: 1132000
time_step_s: 2e-06
max_overlap_fraction: 2.4665363954223793
deep_overlaps_max: 3
force_balance_error_mean: 0.181461182656279
force_balance_error_max: 1.1627622785469178
profile_s: {solve: 559.2320369069932, gather: 113.97790414200755, break: 37.37938485000191, rebuild: 0.007808563}
threaded_steps: 0
unsettled_stages: []
