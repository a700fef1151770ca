# scenarios/second_pile.yaml with the soft method: see README.md in this folder for the settings.
# A dynamic drive: the paper's 1e-6 m a step at 2e-6 s (0.5 m/s) under PFC's local damping 0.7, where
# the resistance depends on the speed (docs/pile-speed.md); fragments kept to the paper's fifth generation.
name: second_pile_soft
solver: {method: soft, time_step: 2.0e-6, damping: 0.7, viscous_damping: 0, multirate_levels: 6, safety: 0.4}
breakage: {min_fragment_radius: 9.0e-5, judge_sub_steps: true}
sample: {bed: ../beds/paper_soft.bed}
piles:
  - {name: first, shape: flat, width: 0.03, x: 0.20, depth: 0.45, advance_per_step: 1.0e-6}
  - {name: second, shape: flat, width: 0.03, x: 0.29, to_tip_of: first, advance_per_step: 1.0e-6}
