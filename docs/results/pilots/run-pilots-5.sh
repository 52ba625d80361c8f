#!/usr/bin/env bash
# Issue 10's never-stall pilots, fifth round: the servo's two constants, for S's 2-segment
# shortfall at one minute (172.8 against Table 3's 185), on S's (and G's) 2-segment seeds,
# each best replayed to 600 s: U, a smaller span (100, S's 150); V, a larger gain (20, S's
# 10). Side by side, one worker each; `run-pilots-5.sh U` runs U alone (this session ran
# U, then V, both beside S's full runs).
set -euo pipefail
cd "$(dirname "$0")/../../.."
pilots=("$@"); [ ${#pilots[@]} -gt 0 ] || pilots=(U V)
for pilot in "${pilots[@]}"; do
    creepture-lab experiment --config docs/results/pilots/never-stall-$pilot.yaml \
        --segments 2 --runs 3 --generations 150 --population 100 --seed 2014 --workers 1 \
        --seconds 120 300 600 --out docs/results/pilots/never-stall-$pilot &
done
wait
