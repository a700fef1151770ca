piles:
  - name: "flat"
    final_tip_N: 85104.45354477283
    final_outer_shaft_N: 17960.43444847014
    final_inner_shaft_N: 0
    final_total_N: 103064.88799324297
    depth_m: 0.45
    steps: 452001
    particles_start: 6500
    particles_end: 18641
    crushed: 4036
    max_generation: 5
    generation_counts: [5964, 3172, 6141, 2984, 342, 38]
    ground_heave_m: 0.05218730820431994
    speed_m_s: 0.5
    inertial_number: 0.0012217886976097047
wall_s: 2616.072668474
steps_per_s: 174.68971925255292
fines_kg: 8.468636183479422
steps: 457001
time_step_s: 2e-06
max_overlap_fraction: 4.705477360534855
deep_overlaps_max: 18
force_balance_error_mean: 0.35146322799022095
force_balance_error_max: 1.257387918454663
profile_s: {solve: 2460.2199284210033, gather: 93.6122484490009, break: 36.854142627999714, rebuild: 0.012871241}
threaded_steps: 0
unsettled_stages: []
