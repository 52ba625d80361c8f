#!/usr/bin/env bash
# Issue 34, "it transfers", by the wave genes' state rule: each 2-segment run's best (GA and
# CMA-ES, seeds 1-10) replayed on 4, 6 and 8 segments with no further evaluation, its
# initial states grown linearly (transfer.sh's rule) or alternately (a, b, a, b, ...; the
# wave-states pilot's). Replays only: about a minute. Then summarise.py.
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
    creepture-lab replay $best --segments $segments --wave-states $rule --seconds 20 60 \
        --json > $OUT/$source-seed-$seed-$rule-on-$segments.json
  done
  done
done
done
