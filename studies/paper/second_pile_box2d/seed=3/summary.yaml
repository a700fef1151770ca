piles:
  - name: "flat"
    held: true
    final_tip_N: 5954.819544219448
    final_outer_shaft_N: 1915.343141736576
    final_inner_shaft_N: 0
    final_total_N: 7870.162685956024
    depth_m: 0.45
    steps: 361600
    particles_start: 6500
    particles_end: 14116
    crushed: 5554
    max_generation: 3
    generation_counts: [5798, 4416, 2816, 1086]
    ground_heave_m: 0.04131859436035146
    speed_m_s: 0.8
    inertial_number: 0.009580773172535816
  - name: "second"
    final_tip_N: 19371.081332607748
    final_outer_shaft_N: 6213.2193849260875
    final_inner_shaft_N: 0
    final_total_N: 25584.300717533835
    depth_m: 0.511183472
    steps: 410547
    particles_start: 14116
    particles_end: 21835
    crushed: 5787
    max_generation: 3
    generation_counts: [5263, 7168, 6970, 2434]
    ground_heave_m: 0.06766056938171394
    speed_m_s: 0.8
    tip_ratio: 3.2530089600132275
    outer_shaft_ratio: 3.2439197183710773
    total_ratio: 3.250796932468493
    inertial_number: 0.0038458975108001323
wall_s: 12479.906444216
steps_per_s: 32.896640839024414
fines_kg: 11.916794518767633
escaped_discs: 0
escaped_kg: 0
steps: 410547
time_step_s: 1.5625e-06
max_overlap_fraction: 0.059993743896484375
deep_overlaps_max: 0
force_balance_error_mean: 0.10613490941620979
force_balance_error_max: 1.4283775978484838
profile_s: {solve: 10472.543831221126, gather: 1798.658556986992, break: 83.19316963500188, rebuild: 5.430507859000001}
threaded_steps: 0
unsettled_stages: []
