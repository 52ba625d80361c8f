#!/usr/bin/env bash
# Issue 10's feedback pilots on rough ground, fourth round: contact events with the gain
# evolved per CPG (k w_ii), from a random start and from zero (no reflex at the start), on
# the second round's setup and seeds (paired with its none and events).
set -euo pipefail
cd "$(dirname "$0")/../../.."
for v in evolved from-zero; do
  creepture-lab experiment --config docs/results/pilots/rough4-events-$v.yaml \
      --segments 4 --runs 2 --generations 60 --population 100 --seed 10 --workers 2 \
      --out docs/results/pilots/rough4-events-$v
done
