# The paper's second pile (scenarios/second_pile.yaml) driven from the end of the flat pile's drive
# instead of driving the first pile again: run scenarios/flat_tip.yaml first (or the shapes sweep,
# scenarios/sweeps/paper_shapes.yaml, whose flat drive of bed 3 this names). Its final.bed holds the
# discs, the run's step and time, the breakage load window and the pile `flat` where it stopped, with
# the figures of its drive; that pile stays in place here and the second one goes down 9 cm from its
# axis until its tip reaches the first's, and summary.yaml gives both piles and the second's ratios to
# the first (docs/beds-and-resume.md). The settings are those of flat_tip.yaml and second_pile.yaml;
# scenarios/sweeps/second_pile_box2d.yaml gives each drive the flat drive of its bed. The soft
# method's: second_pile_from_state.yaml.
name: second_pile_after_flat
solver: {method: box2d, time_step: 1.5625e-6, velocity_iterations: 30, position_iterations: 10}
sample: {bed: "../runs/paper_shapes/seed=3,piles.0.shape=flat/final.bed"}
piles:
  - {name: second, shape: flat, width: 0.03, x: 0.29, to_tip_of: flat, advance_per_step: 1.25e-6}
