#!/usr/bin/env bash
# Issue 10's rough-ground pilots, sixth round: the servo drive on rough ground, 2 segments,
# on the rough comparison's seeds and setup (docs/results/rough/plain/segments-2 is its
# pair: the same command without the servo).
set -euo pipefail
cd "$(dirname "$0")/../../.."
creepture-lab experiment --config docs/results/pilots/rough-servo.yaml --segments 2 --runs 3 \
    --generations 60 --population 100 --seed 2014 --workers 1 \
    --out docs/results/pilots/rough-servo
