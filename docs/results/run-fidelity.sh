#!/usr/bin/env bash
# Issue 8's experiments: Table 3 (2-5 segments, 3 runs each) on the corrected body, on both
# engines and the three presets (pymunk on the paper preset). Resumable: rerunning skips finished runs.
set -euo pipefail
cd "$(dirname "$0")/../.."
common=(--segments 2 3 4 5 --runs 3 --generations 150 --population 100 --seed 2014 --workers 2)
creepture-lab experiment --config original --engine box2d "${common[@]}" --out docs/results/box2d-original
creepture-lab experiment --config paper --engine box2d "${common[@]}" --out docs/results/box2d-paper
creepture-lab experiment --config original-main --engine box2d "${common[@]}" --out docs/results/box2d-original-main
creepture-lab experiment --config paper --engine pymunk "${common[@]}" --out docs/results/pymunk-paper
