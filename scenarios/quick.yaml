# The README's first command: a small box, 600 discs of 2 mm settled and compacted, a flat pile
# driven 4 cm with the soft method (the default; time_step auto follows the smallest fragment).
# Finishes in well under a minute on one core. The grains are 5x weaker than the paper's (crushing
# force 1.9 kN instead of 9.4 kN) so that a pile this short crushes some.
name: quick
solver: {method: soft, time_step: auto}
breakage: {strength_at_1mm: 6.0e5}
container: {width: 0.12, height: 0.20}
sample:
  generate: {count: 600, radius: 0.002}
preparation:
  settle: {max_time: 0.6}
  compact: {force_fraction: 0.5}
piles:
  - name: pile
    shape: flat
    width: 0.02
    x: 0.06
    depth: 0.04
    speed: 0.2                        # m/s, whatever the time step
output:
  frames_at: [0.02, 0.04]
