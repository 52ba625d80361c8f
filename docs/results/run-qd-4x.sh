#!/usr/bin/env bash
# Issue 25's recovery from a bigger repertoire: the map-elites runs of run-qd.sh (4 segments,
# `original` on Box2D, the seeds of Table 3's GA runs, 10 x 10 cells over the front and
# back halves' duty factors, the crossover emitter with tournament 4) for four times the
# evaluations (600 generations: 100 random genomes, then 70 children a generation, 42,030
# evaluations), built once, offline, as Cully et al. build theirs; then adapt on the
# damaged bodies (docs/results/qd_damage.py with QD_MAPS=map-elites-4x, no re-evolving).
# Resumable like run-qd.sh. WORKERS (default 2) sets the worker processes; the results are
# the same for any.
set -euo pipefail
cd "$(dirname "$0")/../.."
for r in ${RUNS:-1 2 3}; do
  ga=docs/results/box2d-original/segments-4/run-$r
  out=docs/results/qd/map-elites-4x/run-$r
  seed=$(python3 -c "import json; print(json.load(open('$ga/replay.json'))['seed'])")
  if [ -f "$out/replay.json" ]; then continue; fi
  if [ -f "$out/checkpoint.npz" ]; then
    creepture-lab evolve --resume "$out" --workers "${WORKERS:-2}"
  else
    creepture-lab evolve --config original --engine box2d --segments 4 --seed "$seed" \
      --generations 600 --algorithm map-elites --descriptors front_duty,back_duty \
      --cells 10 --initial 100 --batch 70 --emitter crossover --tournament 4 \
      --workers "${WORKERS:-2}" --out "$out"
  fi
  creepture-lab replay "$out/best.yaml" --seconds 20 60 --json > "$out/replay.json"
  rm -f "$out/checkpoint.npz" "$out/generations.bin"
done
