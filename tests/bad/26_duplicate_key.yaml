# expect 2: 26_duplicate_key.yaml:5:1: solver: written twice in the same mapping (first at line 3, column 1 | 26_duplicate_key.yaml:10:5: piles.0.x: written twice
# yaml-cpp would keep the first of each silently
solver: {time_step: 5.0e-5}
container: {width: 0.08, height: 0.10}
solver:
  velocity_iterations: 4
piles:
  - depth: 0.02
    x: 0.04
    x: 0.05
