#!/usr/bin/env bash
# Issue 10's steps pilot: without feedback and with evolved contact events, on steps 1.5
# high, 4 segments, 2 paired runs on the rough rounds' seeds.
set -euo pipefail
cd "$(dirname "$0")/../../.."
for v in none events-evolved; do
  creepture-lab experiment --config docs/results/pilots/steps-$v.yaml \
      --segments 4 --runs 2 --generations 60 --population 100 --seed 10 --workers 2 \
      --out docs/results/pilots/steps-$v
done
