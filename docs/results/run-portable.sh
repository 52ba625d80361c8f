#!/usr/bin/env bash
# Issue 35: the headline runs again under portable numerics (world.numerics: portable, the
# default), and the robust fitness against the plain one at the same budget. Resumable:
# rerunning skips finished runs and continues the one in progress.
set -euo pipefail
cd "$(dirname "$0")/../.."
OUT=docs/results/portable
SEGMENTS=${SEGMENTS:-2 4}
# Table 3 on Box2D with `original`, as the README's command (and box2d-original: --seed 2014)
creepture-lab experiment --config original --engine box2d --segments ${TABLE3:-2 3 4 5} \
    --runs 3 --seed 2014 --workers 2 --out $OUT/box2d-original
# robust (the worst of 3: the genome and 2 copies jittered by 1e-9) against plain, paired
# seeds, 60 generations of 100, 2 and 4 segments, both engines
for engine in box2d pymunk; do
  creepture-lab experiment --config original --engine $engine --segments $SEGMENTS --runs 3 \
      --generations 60 --seed 2014 --workers 2 --out $OUT/plain-$engine
  creepture-lab experiment --config $OUT/original-robust.yaml --engine $engine \
      --segments $SEGMENTS --runs 3 --generations 60 --seed 2014 --workers 2 \
      --out $OUT/robust-$engine
done
# This session ran: the 2-segment robust and plain runs first (SEGMENTS=2), then TABLE3="2 3 4"
# and the 4-segment ones (SEGMENTS=4); Table 3's 5 segments came a session later (TABLE3=5,
# the experiment command alone: about 35 minutes with other runs beside it).
# The never-stall servo runs (run-never-stall-S.sh) under portable numerics: this session ran
# one 2-segment run of the 18 (RUNS=1 SEGMENTS_NS=2); the rest is the same command.
creepture-lab experiment --config docs/results/pilots/never-stall-S.yaml \
    --segments ${SEGMENTS_NS:-2 3 4 5 6 8} --runs ${RUNS:-3} --generations 150 --population 100 \
    --seed 2014 --workers 2 --seconds 120 300 600 --out $OUT/never-stall
