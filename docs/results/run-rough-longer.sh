#!/usr/bin/env bash
# Issue 10: does the feedback gaits' deficit on rough ground close with more generations?
# The rough comparison's 2-segment runs (docs/results/rough/, 60 generations) copied to
# docs/results/rough-120/ and continued from their checkpoints to 120 generations.
# Resumable: a run already at 120 generations is left as it is.
set -euo pipefail
cd "$(dirname "$0")/../.."
for v in plain feedback; do
  for r in 1 2 3; do
    src=docs/results/rough/$v/segments-2/run-$r
    dst=docs/results/rough-120/$v/segments-2/run-$r
    if [ ! -d "$dst" ]; then
      mkdir -p "$(dirname "$dst")"
      cp -r "$src" "$dst"
      rm -f "$dst/replay.json"
    fi
    creepture-lab evolve --resume "$dst" --generations 120 --workers 2
  done
done
