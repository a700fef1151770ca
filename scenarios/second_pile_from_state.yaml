# The paper's second flat pile (scenarios/soft/second_pile.yaml), driven from the end of the soft flat
# pile's run instead of driving the first pile again: run scenarios/soft/flat_tip.yaml first. Its
# final.bed holds the discs, the soft method's shear springs, the run's step and time, and the pile
# `flat` where it stopped, with the figures of its drive; that pile stays in place here and the second
# one goes down 9 cm from its axis to its tip, and summary.yaml gives both piles and the second's
# ratios to the first (a final.bed written by a crushbox before bed format 4 carries no figures:
# then the second pile alone; docs/beds-and-resume.md). The settings are those of scenarios/soft/flat_tip.yaml.
name: second_pile_from_state
solver: {method: soft, time_step: 2.0e-6, damping: 0.7, viscous_damping: 0, multirate_levels: 6, safety: 0.4}
breakage: {min_fragment_radius: 9.0e-5, judge_sub_steps: true}
sample: {bed: ../runs/flat_tip_soft/final.bed}
piles:
  - {name: second, shape: flat, width: 0.03, x: 0.29, to_tip_of: flat, advance_per_step: 1.0e-6}
