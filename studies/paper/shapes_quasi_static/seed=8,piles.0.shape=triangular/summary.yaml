piles:
  - name: "flat"
    final_tip_N: 7655.262475520696
    final_outer_shaft_N: 892.1970144245926
    final_inner_shaft_N: 0
    final_total_N: 8547.45948994529
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7356
    crushed: 150
    max_generation: 4
    generation_counts: [6427, 543, 285, 94, 7]
    ground_heave_m: 0.04895942706111234
    speed_m_s: 0.2
    inertial_number: 0.003562524823382245
wall_s: 633.348721979
steps_per_s: 1787.3249928773582
fines_kg: 0.9398863154471334
escaped_discs: 0
escaped_kg: 0
steps: 1132000
time_step_s: 2e-06
max_overlap_fraction: 2.53641179459859
deep_overlaps_max: 1
force_balance_error_mean: 0.17131809676875936
force_balance_error_max: 0.8938886191326584
profile_s: {solve: 493.81880268900505, gather: 98.52527736900282, break: 30.3384855519973, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
