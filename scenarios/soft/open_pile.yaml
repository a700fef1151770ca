# scenarios/open_pile.yaml with the soft method: see README.md in this folder for the settings.
name: open_pile_soft
solver: {method: soft, time_step: 2.0e-6}
breakage: {min_fragment_radius: 9.0e-4}
sample: {bed: ../beds/paper_soft.bed}
piles:
  - {name: open, shape: open, width: 0.03, wall_thickness: 0.001, x: 0.20, depth: 0.45, advance_per_step: 1.0e-6}
