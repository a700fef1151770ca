# A pile moving through nothing: three discs in a far corner, the pile driven in the open.
name: empty_drive
container: {width: 0.2, height: 0.1}
sample:
  discs: [[0.005, 0.005, 0.004], [0.014, 0.005, 0.004], [0.023, 0.005, 0.004]]
preparation:
  settle: {max_time: 0.05}
  compact: {enabled: false}
piles:
  - {name: p, shape: triangular, width: 0.02, x: 0.15, start_gap: 0.03, depth: 0.001, advance_per_step: 1.0e-4}
output: {series_every: 0.001, images: false, vtk: false}
