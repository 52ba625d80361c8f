#!/usr/bin/env bash
# Issue 10's rough-ground pilots, ninth round: the servo against no feedback again, both
# with never-stall pilot X's search (mutation rate 0.05, the paper's state mutation +-0.1),
# on the rough comparison's seeds and setup otherwise (60 generations, 3 runs), for 2, 4
# and 6 segments: at 2 segments the comparison's GA settles early (its runs without
# feedback gain nothing from 60 to 120 generations). The two side by side, one worker each;
# `run-rough-pilots-9.sh servo 2` runs one variant at one segment count.
set -euo pipefail
cd "$(dirname "$0")/../../.."
variants=(${1:-plain servo})
segments=${2:-2 4 6}
for v in "${variants[@]}"; do
    creepture-lab experiment --config docs/results/pilots/rough-$v-X.yaml --segments $segments \
        --runs 3 --generations 60 --population 100 --seed 2014 --workers 1 \
        --out docs/results/pilots/rough-$v-X &
done
wait
