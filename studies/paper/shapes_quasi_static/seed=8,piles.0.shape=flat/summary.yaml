piles:
  - name: "flat"
    final_tip_N: 12301.49729703804
    final_outer_shaft_N: 1499.6429205051613
    final_inner_shaft_N: 0
    final_total_N: 13801.140217543201
    depth_m: 0.45
    steps: 1130000
    particles_start: 6500
    particles_end: 7739
    crushed: 233
    max_generation: 4
    generation_counts: [6388, 746, 446, 151, 8]
    ground_heave_m: 0.038779335077712584
    speed_m_s: 0.2
    inertial_number: 0.0026873094953886556
wall_s: 650.294998197
steps_per_s: 1740.7484343852702
fines_kg: 1.33006815361097
escaped_discs: 12
escaped_kg: 0.7072946793707021
steps: 1132000
time_step_s: 2e-06
max_overlap_fraction: 2.82923281809454
deep_overlaps_max: 2
force_balance_error_mean: 0.17496066885445072
force_balance_error_max: 1.616673692864177
profile_s: {solve: 505.3099211919911, gather: 101.90494043201028, break: 32.26406819499783, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
