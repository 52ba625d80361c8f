#!/usr/bin/env bash
# Issue 25's emitter pilots (docs/notebook.md): 4 segments, `original` on Box2D, a 10 s
# window, 2,970 evaluations (the GA: 42 generations of 100 with 30 elites; map-elites: 100
# random genomes then 41 batches of 70), seeds 1 to 3 for every variant, one worker.
# Usage: pilot.sh NAME [evolve flags...]; NAME=ga runs the GA. Runs go to /tmp/qd-pilots
# (not kept); a finished run is skipped, an interrupted one resumed. The second round, at
# the full runs' scale (20 s, 10,530 evaluations): WINDOW=20 GENERATIONS=150
# PILOTS=/tmp/qd-pilots-full pilot.sh NAME ...
set -euo pipefail
cd "$(dirname "$0")/../../.."
name=$1; shift
root=${PILOTS:-/tmp/qd-pilots}
cfg=$root/pilot.yaml
mkdir -p "$root"
.venv/bin/python -c "import creepture_lab as cl; print(cl.load_config('original')
    .with_value('fitness.seconds', ${WINDOW:-10}.0).to_yaml(), end='')" > "$cfg"
for seed in ${SEEDS:-1 2 3}; do
  out=$root/$name/seed-$seed
  if [ -f "$out/done" ]; then continue; fi
  if [ -f "$out/checkpoint.npz" ]; then
    .venv/bin/creepture-lab evolve --resume "$out" --workers 1
  elif [ "$name" = ga ]; then
    .venv/bin/creepture-lab evolve --config "$cfg" --engine box2d --segments 4 --seed "$seed" \
      --generations "${GENERATIONS:-42}" --population 100 --elites 30 --workers 1 --out "$out" "$@"
  else
    .venv/bin/creepture-lab evolve --config "$cfg" --engine box2d --segments 4 --seed "$seed" \
      --generations "${GENERATIONS:-42}" --algorithm map-elites --descriptors front_duty,back_duty --cells 10 \
      --initial 100 --batch 70 --workers 1 --out "$out" "$@"
  fi
  touch "$out/done"
done
