# A fragment thrown over a side wall (docs/health.md, "Discs thrown out"): the bed the test writes holds
# one 3 mm disc on the floor and a 1 mm fragment just under the right wall's top moving up and right at
# (1, 3) m/s, which takes it over the top (x > 0.2 m while y > 0.1 m) 5 ms after the start. The pile
# moves 2 cm through the air onto the 3 mm disc and 0.5 mm into the ground it makes (too strong to break).
name: thrown_out
solver: {method: soft}
container: {width: 0.2, height: 0.1}
breakage: {strength_at_1mm: 1.0e9}
sample: {bed: thrown_out.bed}
piles:
  - {name: p, shape: flat, width: 0.02, x: 0.1, start_gap: 0.02, depth: 0.0005, speed: 1.0}
output: {series_every: 0.002, images: false, vtk: false}
