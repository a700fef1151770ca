piles:
  - name: "flat"
    final_tip_N: 83331.41900212798
    final_outer_shaft_N: 12753.718328586883
    final_inner_shaft_N: 0
    final_total_N: 96085.13733071486
    depth_m: 0.45
    steps: 452001
    particles_start: 6500
    particles_end: 19698
    crushed: 4901
    max_generation: 5
    generation_counts: [5959, 3083, 6535, 3561, 529, 31]
    ground_heave_m: 0.05639418639298899
    speed_m_s: 0.5
    inertial_number: 0.0011751643522886312
wall_s: 1937.646536211
steps_per_s: 235.85364588406793
fines_kg: 8.847694861817883
escaped_discs: 0
escaped_kg: 0
steps: 457001
time_step_s: 2e-06
max_overlap_fraction: 3.436291387330475
deep_overlaps_max: 27
force_balance_error_mean: 0.2528575863961783
force_balance_error_max: 0.8989762958889226
profile_s: {solve: 1790.4103943589976, gather: 89.3706923910012, break: 37.44332574299921, rebuild: 0}
threaded_steps: 0
unsettled_stages: []
