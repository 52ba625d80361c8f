#!/usr/bin/env bash
# Issue 10's second pilots: 2 segments, 3 runs on the full runs' seeds (--seed 2014, paired
# with never-stall-A-2014, variant A's full runs), 150 generations; each best to 300 s.
# G, the one chosen then, ran into its full runs' directory (docs/results/never-stall until
# S's replaced them there, now pilots/never-stall-G): its pilot is the full runs' 2 segments.
# (F, D's feedback on E's physics, was stopped in its first run and is not kept.)
set -euo pipefail
cd "$(dirname "$0")/../../.."
common=(--segments 2 --runs 3 --generations 150 --population 100 --seed 2014 --workers 2 --seconds 120 300)
for v in D E H; do
  creepture-lab experiment --config docs/results/pilots/never-stall-$v.yaml "${common[@]}" \
      --out docs/results/pilots/never-stall-$v
done
creepture-lab experiment --config docs/results/pilots/never-stall-G.yaml "${common[@]}" \
    --out docs/results/pilots/never-stall-G
