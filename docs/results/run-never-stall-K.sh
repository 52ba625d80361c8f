#!/usr/bin/env bash
# Pilot K's full runs (a 300 s window, worst of 10 parts: docs/notebook.md), in the pilot's
# own directory, whose 2-segment runs are the pilot (the same seeds: --seed 2014). Resumable:
# rerunning skips finished runs and continues the one in progress. About 14 hours here.
set -euo pipefail
cd "$(dirname "$0")/../.."
creepture-lab experiment --config docs/results/pilots/never-stall-K.yaml \
    --segments 2 3 4 5 6 8 --runs 3 --generations 150 --population 100 --seed 2014 \
    --workers 2 --seconds 120 300 600 --out docs/results/pilots/never-stall-K
