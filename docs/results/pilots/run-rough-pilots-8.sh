#!/usr/bin/env bash
# Issue 10's rough-ground pilots, eighth round: the servo drive on rough ground at 4 and 6
# segments (the sixth round ran 2), on the rough comparison's seeds and setup
# (docs/results/rough/plain/segments-4 and -6 are its pairs: the same command without the
# servo). Why: S's flat-ground gaits of 4 and 6 segments went further on unseen rough ground
# than the rough comparison's gaits evolved there (docs/notebook.md, Robustness).
set -euo pipefail
cd "$(dirname "$0")/../../.."
creepture-lab experiment --config docs/results/pilots/rough-servo.yaml --segments 4 6 \
    --runs 3 --generations 60 --population 100 --seed 2014 --workers 2 \
    --out docs/results/pilots/rough-servo
