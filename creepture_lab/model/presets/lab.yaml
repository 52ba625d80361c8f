# The lab's default (what `serve` runs with no --config): the paper's Creepture (Tables 1 and
# 2 on the original body, the `paper` preset) evolved by HybrID: the GA on wave genes with
# alternating states for 30 generations, then on direct genes, the population carried. On
# this config it was ahead of the paper's GA on 3 of 3 pilot seeds at 6,930 evaluations, what
# the lab evaluates in 60 s (docs/results/search/pilot-lab-default.md; docs/notebook.md).
genome:
  encoding: wave
  wave_states: alternate
  switch_after: 30
