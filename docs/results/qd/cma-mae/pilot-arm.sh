#!/usr/bin/env bash
# One CMA-MAE pilot arm at the full budget (100 random genomes, then 70 a generation for 149
# generations: 10,530 evaluations) on the pilot seeds (SEEDS, 9001 and 9002): alpha 0.1,
# patience 1, and the arm's own flags. Resumable.
#   pilot-arm.sh VARIANT FLAGS...   -> pilot/VARIANT/seed-S
set -euo pipefail
cd "$(dirname "$0")/../../../.."
variant=$1
shift
for seed in ${SEEDS:-9001 9002}; do
  out=docs/results/qd/cma-mae/pilot/$variant/seed-$seed
  if [[ -f $out/checkpoint.npz ]]; then
    creepture-lab evolve --resume "$out" --workers 2
  elif ! [[ -f $out/best.yaml ]]; then
    creepture-lab evolve --config original --engine box2d --segments 4 --seed $seed \
      --generations 150 --algorithm map-elites --descriptors front_duty,back_duty --cells 10 \
      --initial 100 --batch 70 --emitter cma-mae --learning-rate 0.1 --patience 1 "$@" \
      --workers 2 --out "$out"
  fi
done
