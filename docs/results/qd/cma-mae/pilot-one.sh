#!/usr/bin/env bash
# Issue 34 pilot, round 3: one CMA-ES instance of 70 (mae-0.1-1) at the full budget (100
# random genomes, then 70 a generation for 149 generations: 10,530 evaluations), on the
# pilot seeds 9001 and 9002, beside round 2's 5 instances of 14 (mae-0.1-5, pilot-longer.sh).
# Round 2 found the best elite held down by the budget split: each of 5 instances gets a
# fifth of it. Same grid, settings and alpha as round 2. Resumable.
# Then: python3 docs/results/qd/cma-mae/tables.py pilot
set -euo pipefail
cd "$(dirname "$0")/../../../.."
for seed in 9001 9002; do
  out=docs/results/qd/cma-mae/pilot/mae-0.1-1/seed-$seed
  if [[ -f $out/checkpoint.npz ]]; then
    creepture-lab evolve --resume "$out" --workers 2
  elif ! [[ -f $out/best.yaml ]]; then
    creepture-lab evolve --config original --engine box2d --segments 4 --seed $seed \
      --generations 150 --algorithm map-elites --descriptors front_duty,back_duty --cells 10 \
      --initial 100 --batch 70 --emitter cma-mae --learning-rate 0.1 --emitters 1 \
      --patience 1 --workers 2 --out "$out"
  fi
done
