#!/usr/bin/env bash
# Issue 34: map-elites with CMA-MAE against the crossover emitter (section 6's) at the
# paper GA's budget (100 random genomes, then 70 a generation for 149 generations: 10,530
# evaluations), 4 segments, Box2D with `original`, portable numerics, a 10 x 10 grid over
# front_duty x back_duty, on seeds 1-3: the seeds of the search experiment's GA runs
# (docs/results/search/runs/segments-4/ga), the anchor. CMA-MAE's settings are the pilot's
# choice (pilot.sh, pilot.md): alpha 0.1, 5 instances. cma-mae-f2: 2 of the 5 rank by
# fitness (pilot-fitness.sh, round 4; VARIANTS=cma-mae-f2 ran it, 2026-12-25). Resumable.
# Then: python3 docs/results/qd/cma-mae/tables.py full
set -euo pipefail
cd "$(dirname "$0")/../../../.."
OUT=docs/results/qd/cma-mae/full
ALPHA=${ALPHA:-0.1}
EMITTERS=${EMITTERS:-5}
for seed in ${SEEDS:-1 2 3}; do
for variant in ${VARIANTS:-cma-mae crossover}; do
  out=$OUT/$variant/seed-$seed
  [[ -f $out/replay.json ]] && continue
  if [[ $variant == crossover ]]; then
    emitter=(--emitter crossover --tournament 4)
  elif [[ $variant == cma-mae-f2 ]]; then
    emitter=(--emitter cma-mae --learning-rate "$ALPHA" --emitters "$EMITTERS"
             --fitness-emitters 2)
  else
    emitter=(--emitter cma-mae --learning-rate "$ALPHA" --emitters "$EMITTERS")
  fi
  if [[ -f $out/checkpoint.npz ]]; then
    creepture-lab evolve --resume "$out" --workers 2
  else
    creepture-lab evolve --config original --engine box2d --segments 4 --seed $seed \
      --generations 150 --algorithm map-elites --descriptors front_duty,back_duty --cells 10 \
      --initial 100 --batch 70 "${emitter[@]}" --workers 2 --out "$out"
  fi
  creepture-lab replay "$out" --seconds 20 60 --json > "$out/replay.json"
done
done
