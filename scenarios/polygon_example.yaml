# Prototyping a new pile geometry: a stepped (concave) pile drawn as a polygon, counter-clockwise,
# origin at the tip centre. Faces whose outward normal points down are tip faces.
name: polygon_example
solver: {method: box2d}
container: {width: 0.12, height: 0.20}
sample:
  generate: {count: 600, radius: 0.002}
preparation:
  settle: {max_time: 0.6}
  compact: {force_fraction: 0.5}
piles:
  - name: stepped
    shape: polygon
    vertices: [[-0.005, 0], [0.005, 0], [0.005, 0.01], [0.012, 0.01], [0.012, 0.3], [-0.012, 0.3], [-0.012, 0.01], [-0.005, 0.01]]
    x: 0.06
    depth: 0.04
    speed: 0.2                        # m/s
