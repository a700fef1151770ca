piles:
  - name: "flat"
    final_tip_N: 101404.18802173359
    final_outer_shaft_N: 18629.66589459806
    final_inner_shaft_N: 0
    final_total_N: 120033.85391633165
    depth_m: 0.45
    steps: 452001
    particles_start: 6500
    particles_end: 20459
    crushed: 5099
    max_generation: 5
    generation_counts: [5932, 3238, 6790, 3949, 522, 28]
    ground_heave_m: 0.053300310450414945
    speed_m_s: 0.5
    inertial_number: 0.0010339459934004492
wall_s: 3457.458883101
steps_per_s: 132.17828915730016
fines_kg: 9.263570215347384
steps: 457001
time_step_s: 2e-06
max_overlap_fraction: 3.466263028384444
deep_overlaps_max: 24
force_balance_error_mean: 0.2567503127905252
force_balance_error_max: 0.8989762958889226
profile_s: {solve: 3269.3474046850192, gather: 109.3070603990014, break: 43.235538140998045, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
