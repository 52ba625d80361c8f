#!/usr/bin/env bash
# Issue 10's feedback pilots on rough ground, first round (pymunk, `paper`): 4 segments, 2
# paired runs each, 60 generations. The events run 2 was stopped at generation 21; the second
# round (run-rough-pilots-2.sh) replaced the rest.
set -euo pipefail
cd "$(dirname "$0")/../../.."
common=(--segments 4 --runs 2 --generations 60 --population 100 --seed 10 --workers 2)
for v in none events; do
  creepture-lab experiment --config docs/results/pilots/rough-$v.yaml "${common[@]}" \
      --out docs/results/pilots/rough-$v
done
