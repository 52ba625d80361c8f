#!/usr/bin/env bash
# Issue 10's never-stall pilots, eighth round: is X's gain over S at 2 segments (+11.3 on
# the mean of three pairs, one of them -7.8) more than its seeds? S and X again on three
# new seeds (--seed 2015), their bests replayed to 300 s. Side by side, one worker each.
set -euo pipefail
cd "$(dirname "$0")/../../.."
for pilot in S X; do
    creepture-lab experiment --config docs/results/pilots/never-stall-$pilot.yaml \
        --segments 2 --runs 3 --generations 150 --population 100 --seed 2015 --workers 1 \
        --seconds 120 300 --out docs/results/pilots/never-stall-$pilot-2015 &
done
wait
