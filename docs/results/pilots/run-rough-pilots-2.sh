#!/usr/bin/env bash
# Issue 10's feedback pilots on rough ground, second round (Box2D, `original`, small gains):
# 4 segments, 2 paired runs each, 60 generations.
set -euo pipefail
cd "$(dirname "$0")/../../.."
common=(--segments 4 --runs 2 --generations 60 --population 100 --seed 10 --workers 2)
for v in none events joint-position joint-angle; do
  creepture-lab experiment --config docs/results/pilots/rough2-$v.yaml "${common[@]}" \
      --out docs/results/pilots/rough2-$v
done
