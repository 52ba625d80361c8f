#!/usr/bin/env bash
# Issue 10's feedback pilots on rough ground, fifth round: a phase-resetting reflex
# (contact_reset, k = 1, gain evolved per CPG) on the second round's setup and seeds, paired
# with its none and the fourth round's evolved events.
set -euo pipefail
cd "$(dirname "$0")/../../.."
creepture-lab experiment --config docs/results/pilots/rough5-reset-evolved.yaml \
    --segments 4 --runs 2 --generations 60 --population 100 --seed 10 --workers 2 \
    --out docs/results/pilots/rough5-reset-evolved
