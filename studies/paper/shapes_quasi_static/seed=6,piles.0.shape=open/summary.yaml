piles:
  - name: "flat"
    final_tip_N: 4297.793179502825
    final_outer_shaft_N: 2922.8392350470654
    final_inner_shaft_N: 17651.87426686173
    final_total_N: 24872.50668141162
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7711
    crushed: 234
    max_generation: 4
    generation_counts: [6401, 719, 473, 115, 3]
    ground_heave_m: 0.031034232035052955
    speed_m_s: 0.2
    inertial_number: 0.004422691996644283
wall_s: 692.01018429
steps_per_s: 1635.8140757154144
fines_kg: 1.3049441996302213
escaped_discs: 1
escaped_kg: 0.001963495408493621
steps: 1132000
time_step_s: 2e-06
max_overlap_fraction: 3.141849627031818
deep_overlaps_max: 3
force_balance_error_mean: 0.15157683834229155
force_balance_error_max: 0.8318167515628584
profile_s: {solve: 510.083296866985, gather: 134.47260800500587, break: 33.7009946879959, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
