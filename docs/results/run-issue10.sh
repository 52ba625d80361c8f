#!/usr/bin/env bash
# Issue 10's full runs (resumable: rerunning skips finished runs and continues the one in
# progress). The variants were chosen by the pilots (docs/results/pilots/, docs/notebook.md).
set -euo pipefail
cd "$(dirname "$0")/../.."
# 1. Rough ground, without feedback and with it: 3 runs each, paired per segment count.
for s in 2 4 6; do
  for v in plain feedback; do
    creepture-lab experiment --config docs/results/rough-$v.yaml --segments $s --runs 3 \
        --generations 60 --population 100 --seed 2014 --workers 2 --out docs/results/rough/$v
  done
done
# 2. Gaits evolved on the slope, for the robustness table (6 segments last, step 4).
creepture-lab experiment --config docs/results/slope.yaml --segments 2 4 --runs 3 \
    --generations 60 --population 100 --seed 2014 --workers 2 --out docs/results/slope
# 3. G's full runs (the first never-stall variant; S's replaced them in never-stall/:
#    run-never-stall-S.sh), each best replayed to 300 s.
creepture-lab experiment --config docs/results/pilots/never-stall-G.yaml --segments 2 3 4 5 6 8 \
    --runs 3 --generations 150 --population 100 --seed 2014 --workers 2 --seconds 120 300 \
    --out docs/results/pilots/never-stall-G
# 4. The slope at 6 segments.
creepture-lab experiment --config docs/results/slope.yaml --segments 6 --runs 3 \
    --generations 60 --population 100 --seed 2014 --workers 2 --out docs/results/slope
