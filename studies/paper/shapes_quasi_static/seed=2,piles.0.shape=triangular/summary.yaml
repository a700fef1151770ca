piles:
  - name: "flat"
    final_tip_N: 11522.053499848204
    final_outer_shaft_N: 1763.727364601637
    final_inner_shaft_N: 0
    final_total_N: 13285.78086444984
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7034
    crushed: 94
    max_generation: 4
    generation_counts: [6453, 349, 178, 52, 2]
    ground_heave_m: 0.04702390281546198
    speed_m_s: 0.2
    inertial_number: 0.0030169237106361345
wall_s: 615.453967265
steps_per_s: 1839.292717586119
fines_kg: 0.6040081546958221
escaped_discs: 0
escaped_kg: 0
steps: 1132000
time_step_s: 2e-06
max_overlap_fraction: 2.396714325630125
deep_overlaps_max: 1
force_balance_error_mean: 0.1420832785129458
force_balance_error_max: 0.7113077219261449
profile_s: {solve: 479.591715826982, gather: 96.57079360600534, break: 28.53689401399853, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
