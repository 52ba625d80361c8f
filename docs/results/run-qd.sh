#!/usr/bin/env bash
# Issue 25: MAP-Elites against the GA at the same number of evaluations, 4 segments, the
# `original` preset on Box2D. The GA's runs are Table 3's (docs/results/box2d-original,
# segments-4: 150 generations of 100 with 30 elites, 10,530 evaluations each); each
# map-elites run takes the same seed and evaluates as many genomes: 100 random, then 70
# children a generation for 149 generations (two elites, each the fittest of 4 drawn, crossed
# by the GA's operator, then mutated: the emitter the pilots chose, docs/notebook.md), on a
# 10 x 10 grid over the front and back halves' duty factors. Resumable: a finished run is
# left as it is, an interrupted one continues. Then the damage cases
# (docs/results/qd_damage.py). WORKERS (default 2) sets the worker processes; the results
# are the same for any. The first emitter's runs (mutants of uniformly chosen elites) are in
# docs/results/qd/mutation-emitter; round 1's choice, tournament 8, which round 2 replaced,
# in docs/results/qd/tournament-8 (TOURNAMENT=8 QD=docs/results/qd/tournament-8). The maps
# at four times the budget, built once as Cully et al. build theirs (600 generations, 42,030
# evaluations), in docs/results/qd/map-elites-4x: GENERATIONS=600 MAPS=map-elites-4x
# QD_REEVOLVE=0 (its tables are named after it: damage-map-elites-4x.md, ...).
set -euo pipefail
cd "$(dirname "$0")/../.."
for r in 1 2 3; do
  ga=docs/results/box2d-original/segments-4/run-$r
  out=${QD:-docs/results/qd}/${MAPS:-map-elites}/run-$r
  seed=$(python3 -c "import json; print(json.load(open('$ga/replay.json'))['seed'])")
  if [ -f "$out/replay.json" ]; then continue; fi
  if [ -f "$out/checkpoint.npz" ]; then
    creepture-lab evolve --resume "$out" --workers "${WORKERS:-2}"
  else
    creepture-lab evolve --config original --engine box2d --segments 4 --seed "$seed" \
      --generations "${GENERATIONS:-150}" --algorithm map-elites --descriptors front_duty,back_duty \
      --cells 10 --initial 100 --batch 70 --emitter crossover --tournament "${TOURNAMENT:-4}" \
      --workers "${WORKERS:-2}" --out "$out"
  fi
  creepture-lab replay "$out/best.yaml" --seconds 20 60 --json > "$out/replay.json"
done
QD_OUT=${QD:-docs/results/qd} QD_MAPS=${MAPS:-map-elites} python3 docs/results/qd_damage.py "$@"
