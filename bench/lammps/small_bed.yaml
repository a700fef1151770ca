# A small soft-method bed for trying the LAMMPS side-by-side bench in seconds (bench/lammps/README.md):
# 800 discs of 3 mm settled under gravity in a 15 cm wide box, no compaction.
name: lammps_small_bed
solver: {method: soft, threads: 1}
container: {width: 0.15, height: 0.30}
sample:
  generate: {count: 800, radius: 0.003}
preparation:
  settle: {max_time: 1.0, speed_tolerance: 1.0e-3}
  compact: {enabled: false}
  save_bed: small.bed        # run.sh overrides it with a path in its work folder
piles: []
output: {images: false, vtk: false}
