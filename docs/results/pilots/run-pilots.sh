#!/usr/bin/env bash
# Issue 10's pilots: 4 segments, 2 paired runs each (the same seeds), 100 generations.
set -euo pipefail
cd "$(dirname "$0")/../../.."
common=(--segments 4 --runs 2 --generations 100 --population 100 --seed 10 --workers 2 --seconds 120 300)
for v in A B C; do
  creepture-lab experiment --config docs/results/pilots/never-stall-$v.yaml "${common[@]}" \
      --out docs/results/pilots/never-stall-$v
done
