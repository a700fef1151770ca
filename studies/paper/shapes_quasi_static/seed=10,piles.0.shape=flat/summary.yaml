piles:
  - name: "flat"
    final_tip_N: 21399.40927825607
    final_outer_shaft_N: 5798.659098634525
    final_inner_shaft_N: 0
    final_total_N: 27198.068376890595
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 8310
    crushed: 370
    max_generation: 4
    generation_counts: [6363, 986, 694, 254, 13]
    ground_heave_m: 0.044658997943607615
    speed_m_s: 0.2
    inertial_number: 0.0019191542723247894
wall_s: 687.773035698
steps_per_s: 1766.4969938331258
fines_kg: 1.8253197217705162
escaped_discs: 1
escaped_kg: 0.00021816615649929117
steps: 1214949
time_step_s: 2e-06
max_overlap_fraction: 2.170770978302404
deep_overlaps_max: 4
force_balance_error_mean: 0.15548625975374797
force_balance_error_max: 0.8842310415790215
profile_s: {solve: 539.2973509850094, gather: 105.04736187800691, break: 31.73532950099736, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
