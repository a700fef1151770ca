# expect 2: sample: more than one of generate / discs / bed
sample:
  generate: {count: 10}
  bed: beds/x.bed
