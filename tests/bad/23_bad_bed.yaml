# expect 2: bad.bed | sample.bed
sample:
  bed: bad.bed
