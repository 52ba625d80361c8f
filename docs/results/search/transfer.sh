#!/usr/bin/env bash
# Issue 34, "it transfers": each 2-segment run's best (a 2-segment genome is a wave genome)
# and each 4-segment wave run's best, replayed on 4, 6 and 8 segments with no further
# evaluation, then fine-tuned directly on 8 segments for 1,008 evaluations (CMA-ES from it,
# step 0.1: 48 generations of 21). States grow linearly, the rule these runs were made
# with (transfer-states.sh: by either rule). Resumable: a finished fine-tuning run is skipped.
set -euo pipefail
cd "$(dirname "$0")/../../.."
RUNS=docs/results/search/runs
OUT=docs/results/search/transfer
mkdir -p $OUT
for source in segments-2/ga segments-2/cma-es segments-4/ga-wave segments-4/cma-es-wave; do
for seed in ${SEEDS:-1 2 3}; do
  best=$RUNS/$source/seed-$seed/best.yaml
  [[ -f $best ]] || continue
  name=${source/\//-}-seed-$seed
  for segments in 4 6 8; do
    creepture-lab replay $best --segments $segments --wave-states linear --seconds 20 60 --json \
        > $OUT/$name-on-$segments.json
  done
  out=$OUT/finetune-8/$name
  if [[ -f $out/best.yaml && $(($(wc -l < $out/history.csv) - 1)) -ge 48 ]]; then continue; fi
  if [[ -f $out/checkpoint.npz ]]; then
    creepture-lab evolve --resume $out --workers 2
  else
    creepture-lab evolve --config original --engine box2d --segments 8 --algorithm cma-es \
        --sigma 0.1 --from $best --wave-states linear --generations 48 --seed $seed --workers 2 --out $out
  fi
  creepture-lab replay $out --seconds 20 60 --json > $out/replay.json
done
done
