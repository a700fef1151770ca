piles:
  - name: "first"
    final_tip_N: 89911.41422324887
    final_outer_shaft_N: 15354.803591719317
    final_inner_shaft_N: 0
    final_total_N: 105266.21781496819
    depth_m: 0.45
    steps: 452001
    particles_start: 6500
    particles_end: 19854
    crushed: 4891
    max_generation: 5
    generation_counts: [5947, 3171, 6619, 3566, 524, 27]
    ground_heave_m: 0.05578298898968215
    speed_m_s: 0.5
    inertial_number: 0.0011257159093931662
  - name: "second"
    final_tip_N: 92574.52359074538
    final_outer_shaft_N: 33684.14673528549
    final_inner_shaft_N: 0
    final_total_N: 126258.67032603087
    depth_m: 0.514086583
    steps: 516087
    particles_start: 19854
    particles_end: 33819
    crushed: 5073
    max_generation: 5
    generation_counts: [5417, 6073, 13701, 7471, 1078, 79]
    ground_heave_m: 0.0533571180071819
    speed_m_s: 0.5
    tip_ratio: 1.0296192579162868
    outer_shaft_ratio: 2.193720455887237
    total_ratio: 1.1994225017940912
    inertial_number: 0.0007567922569748523
wall_s: 11801.599226737
steps_per_s: 82.45390995784959
fines_kg: 17.919910632272988
escaped_discs: 0
escaped_kg: 0
steps: 973088
time_step_s: 2e-06
max_overlap_fraction: 3.436291387330475
deep_overlaps_max: 38
force_balance_error_mean: 0.17975684934758168
force_balance_error_max: 0.8989762958889226
profile_s: {solve: 11018.602243046918, gather: 451.08201518899506, break: 176.6394222150094, rebuild: 0.019472124}
threaded_steps: 0
unsettled_stages: []
