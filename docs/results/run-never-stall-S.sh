#!/usr/bin/env bash
# The never-stall runs: pilot S's full runs (G's fitness with the servo drive:
# docs/notebook.md), whose 2-segment runs are the pilot (the same seeds: --seed 2014); made
# in docs/results/pilots/never-stall-S, moved to docs/results/never-stall when all 18 had
# run. Resumable: rerunning skips finished runs and continues the one in progress. S's 18
# runs took about 5 hours here over two sessions (G's: about 5.5).
# (The first session started it as `--segments 3 4 5 6 8 --workers 1` beside the pilot's last
# run: the same runs, since a run's seed depends only on --seed, its segments and its number.)
set -euo pipefail
cd "$(dirname "$0")/../.."
creepture-lab experiment --config docs/results/pilots/never-stall-S.yaml \
    --segments 2 3 4 5 6 8 --runs 3 --generations 150 --population 100 --seed 2014 \
    --workers 2 --seconds 120 300 600 --out docs/results/never-stall
