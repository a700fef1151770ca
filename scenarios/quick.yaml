# The README's first command: a small box, 600 discs settled and compacted, a flat pile driven 6 cm.
# Finishes in well under a minute on one core.
name: quick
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
    advance_per_step: 2.0e-5
output:
  frames_at: [0.02, 0.04]
