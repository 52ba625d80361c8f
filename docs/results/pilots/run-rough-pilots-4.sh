#!/usr/bin/env bash
# Issue 10's feedback pilots on rough ground, fourth round: contact events with the gain
# evolved per CPG (k w_ii), on the second round's setup and seeds (paired with its none
# and events).
set -euo pipefail
cd "$(dirname "$0")/../../.."
creepture-lab experiment --config docs/results/pilots/rough4-events-evolved.yaml \
    --segments 4 --runs 2 --generations 60 --population 100 --seed 10 --workers 2 \
    --out docs/results/pilots/rough4-events-evolved
