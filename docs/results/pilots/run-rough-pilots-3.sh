#!/usr/bin/env bash
# Issue 10's feedback pilots on rough ground, third round: the second round's none and
# events, evolved on a new rough ground every generation (world.terrain_draw: random) so a
# gait cannot learn one ground; the same seeds as the second round (paired with it).
set -euo pipefail
cd "$(dirname "$0")/../../.."
common=(--segments 4 --runs 2 --generations 60 --population 100 --seed 10 --workers 2)
for v in none events; do
  creepture-lab experiment --config docs/results/pilots/rough3-$v.yaml "${common[@]}" \
      --out docs/results/pilots/rough3-$v
done
