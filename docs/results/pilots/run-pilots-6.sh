#!/usr/bin/env bash
# Issue 10's never-stall pilots, sixth round: search diversity, for S's 2-segment shortfall
# at one minute (172.8 against Table 3's 185; the GA settles by generation 45-60), on S's
# 2-segment seeds, each best replayed to 600 s: W, five times the mutation rate (0.05); X,
# W with the paper's state mutation (+-0.1). Side by side, one worker each.
set -euo pipefail
cd "$(dirname "$0")/../../.."
pilots=("$@"); [ ${#pilots[@]} -gt 0 ] || pilots=(W X)
for pilot in "${pilots[@]}"; do
    creepture-lab experiment --config docs/results/pilots/never-stall-$pilot.yaml \
        --segments 2 --runs 3 --generations 150 --population 100 --seed 2014 --workers 1 \
        --seconds 120 300 600 --out docs/results/pilots/never-stall-$pilot &
done
wait
