#!/usr/bin/env bash
# Issue 34 pilot: map-elites' emitters at a third of the budget (100 random genomes, then 70
# a generation for 49 generations: 3,530 evaluations), 4 segments, Box2D with `original`,
# the grid of section 6 (10 x 10 over front_duty x back_duty), on pilot seeds 9001 and 9002,
# which the full runs leave out. Resumable. Then: python3 docs/results/qd/cma-mae/tables.py pilot
# A variant is crossover, or mae-ALPHA-EMITTERS[-pPATIENCE]. Round 2 (after the first full
# runs restarted their instances every 8-10 generations): VARIANTS="mae-0.1-5-p10 mae-0.1-5-p30"
set -euo pipefail
cd "$(dirname "$0")/../../../.."
OUT=docs/results/qd/cma-mae/pilot
for seed in 9001 9002; do
for variant in ${VARIANTS:-crossover mae-0.01-5 mae-0.1-5 mae-1-5 mae-0.01-2}; do
  out=$OUT/$variant/seed-$seed
  [[ -f $out/best.yaml && $(($(wc -l < $out/history.csv) - 1)) -ge 50 ]] && continue
  if [[ $variant == crossover ]]; then
    emitter=(--emitter crossover --tournament 4)
  else
    IFS=- read -r _ alpha emitters patience <<< "$variant"
    emitter=(--emitter cma-mae --learning-rate "$alpha" --emitters "$emitters"
             --patience "${patience:-p1}")
    emitter[-1]=${emitter[-1]#p}
  fi
  if [[ -f $out/checkpoint.npz ]]; then
    creepture-lab evolve --resume "$out" --workers 2
  else
    creepture-lab evolve --config original --engine box2d --segments 4 --seed $seed \
      --generations 50 --algorithm map-elites --descriptors front_duty,back_duty --cells 10 \
      --initial 100 --batch 70 "${emitter[@]}" --workers 2 --out "$out"
  fi
done
done
