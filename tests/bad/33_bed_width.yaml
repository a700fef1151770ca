# expect 2: sample.bed: the bed's container is 0.03 m wide, the scenario's 0.4 m (they must match: container.width 0.03)
sample:
  bed: narrow.bed
piles: []
