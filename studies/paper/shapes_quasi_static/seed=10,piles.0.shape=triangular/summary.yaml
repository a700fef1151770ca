piles:
  - name: "flat"
    final_tip_N: 16782.987146424402
    final_outer_shaft_N: 2254.7321707842734
    final_inner_shaft_N: 0
    final_total_N: 19037.719317208677
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7359
    crushed: 157
    max_generation: 4
    generation_counts: [6425, 557, 278, 97, 2]
    ground_heave_m: 0.04326464163897292
    speed_m_s: 0.2
    inertial_number: 0.0024059415379892304
wall_s: 660.017208961
steps_per_s: 1840.7838212469858
fines_kg: 0.9696152418770456
escaped_discs: 0
escaped_kg: 0
steps: 1214949
time_step_s: 2e-06
max_overlap_fraction: 2.4050009124356455
deep_overlaps_max: 2
force_balance_error_mean: 0.14236437162905824
force_balance_error_max: 0.7551656361246806
profile_s: {solve: 517.8605892809788, gather: 102.1070838620033, break: 29.110545163997287, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
