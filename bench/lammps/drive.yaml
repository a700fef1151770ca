# The crushbox half of the LAMMPS side-by-side bench (bench/lammps/README.md): a flat 3 cm pile
# driven into a bed with breakage off, under a contact law LAMMPS's gran/hooke/history can match:
# PFC's linear springs and friction (the defaults), no local damping, normal viscous damping.
# side_by_side.py sets the bed, the container, the pile's x and depth, the time step and the damping.
name: lammps_drive
solver: {method: soft, threads: 1, damping: 0, viscous_damping: 0.2}
breakage: {enabled: false}
sample: {bed: small.bed}
piles:
  - {name: flat, shape: flat, width: 0.03, depth: 0.10}
output: {images: false, vtk: false, frames_at: [], checkpoint_every: 1.0e+9}
