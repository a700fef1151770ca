piles:
  - name: "flat"
    final_tip_N: 8943.195495349708
    final_outer_shaft_N: 1807.6234616513254
    final_inner_shaft_N: 0
    final_total_N: 10750.818957001033
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 6913
    crushed: 63
    max_generation: 2
    generation_counts: [6449, 398, 66]
    ground_heave_m: 0.047846686339042654
    speed_m_s: 0.2
    inertial_number: 0.0034821372713680437
wall_s: 616.511677383
steps_per_s: 1836.1371593238443
fines_kg: 0.6137013982325062
escaped_discs: 0
escaped_kg: 0
steps: 1132000
time_step_s: 2e-06
max_overlap_fraction: 1.1220619770177738
deep_overlaps_max: 1
force_balance_error_mean: 0.1577883698161957
force_balance_error_max: 0.7319266910410328
profile_s: {solve: 481.9031282819874, gather: 94.60012590399752, break: 29.30077966599757, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
