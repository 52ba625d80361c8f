#!/usr/bin/env bash
# Issue 10's rough-ground pilots, seventh round: contact events on the servo drive, 2
# segments, paired with round 6's servo runs (the same seeds, the same command less the
# feedback).
set -euo pipefail
cd "$(dirname "$0")/../../.."
creepture-lab experiment --config docs/results/pilots/rough-servo-events.yaml --segments 2 \
    --runs 3 --generations 60 --population 100 --seed 2014 --workers 1 \
    --out docs/results/pilots/rough-servo-events
