#!/usr/bin/env bash
# Issue 34 pilot, round 3: one CMA-ES instance of 70 (mae-0.1-1) at the full budget (100
# random genomes, then 70 a generation for 149 generations: 10,530 evaluations), on the
# pilot seeds 9001 and 9002, beside round 2's 5 instances of 14 (mae-0.1-5, pilot-longer.sh).
# Round 2 found the best elite held down by the budget split: each of 5 instances gets a
# fifth of it. Same grid, settings and alpha as round 2. Resumable.
# Then: python3 docs/results/qd/cma-mae/tables.py pilot
set -euo pipefail
exec "$(dirname "$0")/pilot-arm.sh" mae-0.1-1 --emitters 1
