#!/usr/bin/env bash
# Issue 34, "it transfers", by the wave genes' state rule: each 2-segment run's best (GA and
# CMA-ES, seeds 1-10) replayed on 4, 6 and 8 segments with no further evaluation, its
# initial states grown linearly (transfer.sh's rule) or alternately (a, b, a, b, ...; the
# wave-states pilot's); then, as transfer.sh does for the linear rule, seeds 1-3 fine-tuned
# directly on 8 segments from the alternately grown genome for 1,008 evaluations (CMA-ES,
# step 0.1: 48 generations of 21). Resumable. Then summarise.py.
set -euo pipefail
cd "$(dirname "$0")/../../.."
RUNS=docs/results/search/runs
OUT=docs/results/search/transfer/states
mkdir -p $OUT
for source in ga cma-es; do
for seed in 1 2 3 4 5 6 7 8 9 10; do
  best=$RUNS/segments-2/$source/seed-$seed/best.yaml
  [[ -f $best ]] || continue
  for rule in linear alternate; do
  for segments in 4 6 8; do
    json=$OUT/$source-seed-$seed-$rule-on-$segments.json
    [[ -s $json ]] || creepture-lab replay $best --segments $segments --wave-states $rule \
        --seconds 20 60 --json > $json
  done
  done
done
done
for source in ga cma-es; do
for seed in 1 2 3; do
  out=$OUT/finetune-8/$source-seed-$seed-alternate
  [[ -f $out/replay.json ]] && continue
  if [[ -f $out/checkpoint.npz ]]; then
    creepture-lab evolve --resume $out --workers 2
  else
    creepture-lab evolve --config original --engine box2d --segments 8 --algorithm cma-es \
        --sigma 0.1 --from $RUNS/segments-2/$source/seed-$seed/best.yaml \
        --wave-states alternate --generations 48 --seed $seed --workers 2 --out $out
  fi
  creepture-lab replay $out --seconds 20 60 --json > $out/replay.json
done
done
