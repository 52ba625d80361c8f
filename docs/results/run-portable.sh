#!/usr/bin/env bash
# Issue 35: the headline runs again under portable numerics (world.numerics: portable, the
# default), and the robust fitness against the plain one at the same budget. Resumable:
# rerunning skips finished runs and continues the one in progress.
set -euo pipefail
cd "$(dirname "$0")/../.."
OUT=docs/results/portable
# robust (the worst of 3: the genome and 2 copies jittered by 1e-9) against plain, paired
# seeds, 60 generations of 100, 2 segments, both engines
for engine in box2d pymunk; do
  creepture-lab experiment --config original --engine $engine --segments 2 --runs 3 \
      --generations 60 --seed 2014 --workers 2 --out $OUT/plain-$engine
  creepture-lab experiment --config $OUT/original-robust.yaml --engine $engine --segments 2 \
      --runs 3 --generations 60 --seed 2014 --workers 2 --out $OUT/robust-$engine
done
# Table 3 on Box2D with `original`, as the README's command (and box2d-original: --seed 2014)
creepture-lab experiment --config original --engine box2d --segments 2 3 4 5 --runs 3 \
    --seed 2014 --workers 2 --out $OUT/box2d-original
