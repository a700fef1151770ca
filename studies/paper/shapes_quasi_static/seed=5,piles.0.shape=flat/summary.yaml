piles:
  - name: "flat"
    final_tip_N: 20510.71671809092
    final_outer_shaft_N: 1588.7041802825138
    final_inner_shaft_N: 0
    final_total_N: 22099.420898373435
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 8365
    crushed: 387
    max_generation: 4
    generation_counts: [6356, 1016, 693, 283, 17]
    ground_heave_m: 0.04321437322999433
    speed_m_s: 0.2
    inertial_number: 0.0019485953425520397
wall_s: 662.093133823
steps_per_s: 1720.387875679902
fines_kg: 1.8877038797086614
escaped_discs: 16
escaped_kg: 0.23986156872894282
steps: 1139057
time_step_s: 2e-06
max_overlap_fraction: 2.9493216386998027
deep_overlaps_max: 3
force_balance_error_mean: 0.154973471501619
force_balance_error_max: 0.8688337917099758
profile_s: {solve: 512.709851130004, gather: 105.0823420620045, break: 33.48320704199938, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
