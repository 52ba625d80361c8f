#!/usr/bin/env bash
# Issue 10's full runs (resumable: rerunning skips finished runs). The feedback variant for
# the rough-terrain comparison is docs/results/rough-feedback.yaml, chosen from the pilots.
set -euo pipefail
cd "$(dirname "$0")/../.."
creepture-lab experiment --config docs/results/never-stall.yaml --segments 2 3 4 5 6 8 \
    --runs 3 --generations 150 --population 100 --seed 2014 --workers 2 --seconds 120 300 \
    --out docs/results/never-stall
while ! [ -f docs/results/rough-feedback.yaml ]; do sleep 30; done
common=(--segments 2 4 6 --runs 3 --generations 100 --population 100 --seed 2014 --workers 2)
creepture-lab experiment --config docs/results/rough-plain.yaml "${common[@]}" \
    --out docs/results/rough/plain
creepture-lab experiment --config docs/results/rough-feedback.yaml "${common[@]}" \
    --out docs/results/rough/feedback
creepture-lab experiment --config docs/results/slope.yaml "${common[@]}" --out docs/results/slope
