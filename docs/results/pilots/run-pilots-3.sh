#!/usr/bin/env bash
# Issue 10's never-stall pilots, third round: K (a 300 s window, worst of 10 parts) on G's
# 2-segment seeds (G's d300 / d60 4.97, 3.06 and 4.81), each best replayed to 600 s
# as well, to see past the window.
set -euo pipefail
cd "$(dirname "$0")/../../.."
creepture-lab experiment --config docs/results/pilots/never-stall-K.yaml --segments 2 \
    --runs 3 --generations 150 --population 100 --seed 2014 --workers 2 \
    --seconds 120 300 600 --out docs/results/pilots/never-stall-K
