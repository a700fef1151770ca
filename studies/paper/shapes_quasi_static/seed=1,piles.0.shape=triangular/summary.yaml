piles:
  - name: "flat"
    final_tip_N: 9025.360025211177
    final_outer_shaft_N: 1954.845827962465
    final_inner_shaft_N: 0
    final_total_N: 10980.205853173642
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7373
    crushed: 153
    max_generation: 4
    generation_counts: [6424, 566, 294, 85, 4]
    ground_heave_m: 0.04372946783876486
    speed_m_s: 0.2
    inertial_number: 0.003276359179461562
wall_s: 626.94656402
steps_per_s: 1811.9566565863831
fines_kg: 0.9912773231661214
escaped_discs: 0
escaped_kg: 0
steps: 1136000
time_step_s: 2e-06
max_overlap_fraction: 1.793341464800856
deep_overlaps_max: 1
force_balance_error_mean: 0.16066293152610517
force_balance_error_max: 0.8760261916676056
profile_s: {solve: 488.47608406699186, gather: 98.29029838400753, break: 29.311764565998406, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
