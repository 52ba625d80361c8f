#!/usr/bin/env bash
# Issue 10's never-stall pilots, fourth round: the servo drive (body.drive: servo) with G's
# fitness (120 s, worst of 4 parts), at two spans (S: 150, T: 300), on G's 2-segment seeds
# (G's d300 / d60 4.97, 3.06 and 4.81), each best replayed to 600 s. S and T run side by side.
# S's pilot ran into pilots/never-stall-S; with its full runs (run-never-stall-S.sh) it is
# now docs/results/never-stall, where a rerun resumes.
set -euo pipefail
cd "$(dirname "$0")/../../.."
for pilot in S T; do
    out=docs/results/pilots/never-stall-$pilot
    [ "$pilot" != S ] || out=docs/results/never-stall
    creepture-lab experiment --config docs/results/pilots/never-stall-$pilot.yaml \
        --segments 2 --runs 3 --generations 150 --population 100 --seed 2014 --workers 1 \
        --seconds 120 300 600 --out "$out" &
done
wait
