# expect 2: sample.bed: | does not exist
sample:
  bed: beds/never_made.bed
