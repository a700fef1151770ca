# expect 2: sample.bed: | does not exist | whose piles list is empty)
sample:
  bed: beds/never_made.bed
