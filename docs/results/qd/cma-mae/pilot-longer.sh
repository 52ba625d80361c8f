#!/usr/bin/env bash
# Issue 34 pilot, round 2: the full runs (run.sh) restarted their CMA-ES instances 72 to 89
# times, mostly after the pilot's horizon, so patience is piloted at the full budget: the
# pilot runs of alpha 0.1 with patience 1 and 10 continue to 150 generations (10,530
# evaluations; a resumed run is the uninterrupted one). Then: tables.py pilot
set -euo pipefail
cd "$(dirname "$0")/../../../.."
for seed in 9001 9002; do
for variant in mae-0.1-5 mae-0.1-5-p10; do
  creepture-lab evolve --resume docs/results/qd/cma-mae/pilot/$variant/seed-$seed \
    --generations 150 --workers 2
done
done
