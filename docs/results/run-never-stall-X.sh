#!/usr/bin/env bash
# Issue 10: the full runs of never-stall pilot X (S, the servo drive, with mutation rate
# 0.05 and the paper's state mutation +-0.1), 3 each for 3, 4, 5, 6 and 8 segments, beside
# its pilot's 2-segment runs (the same command with one worker: the same runs). Resumable
# (`experiment` skips finished runs and resumes a started one from its checkpoint); S's
# took 10 to 14 minutes a run here with two workers alone, so about 3 to 4 hours. Begun
# 2026-12-15 at 3 segments, after X led S in five of six 2-segment seed pairs.
set -euo pipefail
cd "$(dirname "$0")/../.."
creepture-lab experiment --config docs/results/pilots/never-stall-X.yaml \
    --segments ${1:-3 4 5 6 8} --runs 3 --generations 150 --population 100 --seed 2014 \
    --workers 2 --seconds 120 300 600 --out docs/results/pilots/never-stall-X
