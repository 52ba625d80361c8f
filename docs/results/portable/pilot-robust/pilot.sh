#!/usr/bin/env bash
# Issue 35, the robust fitness, round 2 pilot (results.md section 7 missed the goal with the
# worst of 3 copies over the 20 s window): does scoring the 60 s horizon, or jittering by
# more, bring the 60 s spread down? 2 segments, Box2D, 60 generations of 100 (the plain
# runs' budget), seed 3001 (2 runs, their seeds derived from it), left out of the full runs (seed 2014).
# Resumable. Then: python docs/results/portable/pilot-robust/spreads.py
set -euo pipefail
cd "$(dirname "$0")"
# Round 3 (a session later): robust-60s-k8, the worst of 8 over 60 s. Round 4
# (2026-12-24): robust-60s-k4-drawn, the worst of 4 over 60 s with the copies drawn anew
# each generation (fitness.jitter_draw random), so the elites are scored again.
for variant in robust-60s plain-60s robust-20s-1e-6 plain robust-60s-k8 robust-60s-k4-drawn; do
  config=$variant.yaml; [[ $variant == plain ]] && config=original
  creepture-lab experiment --config $config --engine box2d --segments 2 --runs 2 \
      --generations 60 --seed 3001 --workers 2 --out $variant
done
# Round 4b (2026-12-24): two more runs each (seed 3002) of the drawn copies and of the two
# it is read against, the worst of 5 fixed copies and the plain 60 s window.
for variant in robust-60s-k4-drawn robust-60s plain-60s; do
  creepture-lab experiment --config $variant.yaml --engine box2d --segments 2 --runs 2 \
      --generations 60 --seed 3002 --workers 2 --out $variant/seed-3002
done
# Round 5 (2026-12-24, a session later): round 4's drawn copies, each elite scored by the
# worst of all its generations' scores (ga.elite_fitness worst), on round 4's seeds.
for seed in 3001 3002; do
  out=robust-60s-k4-drawn-worst; [[ $seed == 3002 ]] && out=$out/seed-3002
  creepture-lab experiment --config robust-60s-k4-drawn-worst.yaml --engine box2d \
      --segments 2 --runs 2 --generations 60 --seed $seed --workers 2 --out $out
done
# Confirm (2026-12-24, a session later): the closing pick (creepture-lab pick) on seeds the
# final-selection pilot did not use, round 4's drawn copies beside the plain 60 s window.
# Then: python docs/results/portable/pilot-robust/confirm_pick.py
for seed in 3003 3004; do
  for variant in robust-60s-k4-drawn plain-60s; do
    creepture-lab experiment --config $variant.yaml --engine box2d --segments 2 --runs 2 \
        --generations 60 --seed $seed --workers 2 --out $variant/seed-$seed
  done
done
# Round 6 (2026-12-25): less pressure, so that the distance costs less: the worst of 2 copies
# drawn each generation (round 4 had 4), on the confirm round's seeds, each run then picked
# and read beside round 4's picks there (confirm_pick.py).
for seed in 3003 3004; do
  creepture-lab experiment --config robust-60s-k2-drawn.yaml --engine box2d --segments 2 \
      --runs 2 --generations 60 --seed $seed --workers 2 --out robust-60s-k2-drawn/seed-$seed
done
# Round 7 (2026-12-25): round 6 left no gait that holds (its picks 42.4 %, 0 of 4 within
# 5 %), so the point between it and round 4: the worst of 3 drawn copies, same seeds.
for seed in 3003 3004; do
  creepture-lab experiment --config robust-60s-k3-drawn.yaml --engine box2d --segments 2 \
      --runs 2 --generations 60 --seed $seed --workers 2 --out robust-60s-k3-drawn/seed-$seed
done
# The other engine (2026-12-25): round 4's drawn copies and the plain 60 s window on pymunk,
# 3 runs from seed 3005 (no pilot used it), each then picked by confirm_pick.py.
for variant in robust-60s-k4-drawn plain-60s; do
  creepture-lab experiment --config $variant.yaml --engine pymunk --segments 2 --runs 3 \
      --generations 60 --seed 3005 --workers 2 --out pymunk/$variant/seed-3005
done
# And at 4 segments (2026-12-25), the same 3 runs from seed 3005.
for variant in robust-60s-k4-drawn plain-60s; do
  creepture-lab experiment --config $variant.yaml --engine pymunk --segments 4 --runs 3 \
      --generations 60 --seed 3005 --workers 2 --out pymunk/$variant/seed-3005-segments-4
done
# The goal table's last cell (2026-12-25): the same 3 runs from seed 3005 on Box2D at 4
# segments, each then picked by confirm_pick.py.
for variant in plain-60s robust-60s-k4-drawn; do
  creepture-lab experiment --config $variant.yaml --engine box2d --segments 4 --runs 3 \
      --generations 60 --seed 3005 --workers 2 --out $variant/seed-3005-segments-4
done
# Pilot (2026-12-25): on pymunk no gait held under round 4's pressure. A larger jitter to
# select with than to measure with: the worst of 4 drawn copies jittered by 1e-6 (the pick
# selects with the run's own jitter; the spread is measured at 1e-9), beside round 4 on the
# same seed, 3006 (2 runs each, left out of any later full runs), each run then picked.
for variant in robust-60s-k4-drawn-1e-6 robust-60s-k4-drawn; do
  creepture-lab experiment --config $variant.yaml --engine pymunk --segments 2 --runs 2 \
      --generations 60 --seed 3006 --workers 2 --out pymunk/$variant/seed-3006
done
# Round 8 (2026-12-25): pressure that arrives late. Round 4's drawn copies only from
# generation 41 of 60 (fitness.jitters_from), so the search first finds a fast gait plain;
# on the confirm round's seeds, paired with round 4 and the plain 60 s runs there, each run
# then picked (confirm_pick.py).
for seed in 3003 3004; do
  creepture-lab experiment --config robust-60s-k4-late.yaml --engine box2d --segments 2 \
      --runs 2 --generations 60 --seed $seed --workers 2 --out robust-60s-k4-late/seed-$seed
done
# Pilot (2026-12-25): more copies on pymunk, the worst of 8 drawn copies, beside round 4's
# pilot runs on seed 3006, each run then picked.
creepture-lab experiment --config robust-60s-k8-drawn.yaml --engine pymunk --segments 2 \
    --runs 2 --generations 60 --seed 3006 --workers 2 --out pymunk/robust-60s-k8-drawn/seed-3006
