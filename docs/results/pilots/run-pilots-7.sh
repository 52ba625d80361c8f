#!/usr/bin/env bash
# Issue 10's never-stall pilots, seventh round: Y, X with the paper's two-point crossover,
# on S's 2-segment seeds, its best replayed to 600 s (one worker, beside the ninth rough
# round).
set -euo pipefail
cd "$(dirname "$0")/../../.."
creepture-lab experiment --config docs/results/pilots/never-stall-Y.yaml \
    --segments 2 --runs 3 --generations 150 --population 100 --seed 2014 --workers 1 \
    --seconds 120 300 600 --out docs/results/pilots/never-stall-Y
