# expect 2: piles.0.vertices: | cross
piles:
  - name: bowtie
    shape: polygon
    vertices: [[-0.01, 0], [0.01, 0.1], [0.01, 0], [-0.01, 0.1]]
