#!/usr/bin/env bash
# Issue 10: the full runs of never-stall pilot X (S, the servo drive, with mutation rate
# 0.05 and the paper's state mutation +-0.1), 3 each for 3, 4, 5, 6 and 8 segments, beside
# its pilot's 2-segment runs (the same command with one worker: the same runs). Resumable
# (`experiment` skips finished runs and resumes a started one from its checkpoint); S's
# took 10 to 14 minutes a run here with two workers alone (X's 3- and 4-segment runs 6 to
# 10). Run 2026-12-15 for 3 and 4 segments, after X led S in five of six 2-segment seed
# pairs, and stopped there: its 4-segment run 1 stalls (d300 / d60 2.88), so by the rule
# set down before it ran (docs/notebook.md) S's stay the never-stall runs.
set -euo pipefail
cd "$(dirname "$0")/../.."
creepture-lab experiment --config docs/results/pilots/never-stall-X.yaml \
    --segments ${1:-3 4 5 6 8} --runs 3 --generations 150 --population 100 --seed 2014 \
    --workers 2 --seconds 120 300 600 --out docs/results/pilots/never-stall-X
