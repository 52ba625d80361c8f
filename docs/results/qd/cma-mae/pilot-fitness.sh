#!/usr/bin/env bash
# Issue 34 pilot, round 4: CMA-MAE with some of its instances ranking by fitness
# (search.fitness_emitters, CMA-ME's optimizing emitters), at the full budget (100 random
# genomes, then 70 a generation for 149 generations: 10,530 evaluations), on the pilot
# seeds 9001 and 9002, beside round 2's mae-0.1-5 (5 instances of 14, all by improvement).
# Rounds 2 and 3 found the best elite stuck at about 35 (the GA champion: 49 to 58), with
# neither the restarts nor the budget split the cause: what is left is the ranking.
# The rule, written before the runs: an arm goes on to full runs (seeds 1-3) if on both
# seeds its best elite beats mae-0.1-5's by at least 15 % (40.1 on 9001, 41.1 on 9002) and
# its QD score keeps at least 0.9 x mae-0.1-5's (5257, 5542). Of two that pass, the one
# with the higher median best elite. Arms: FITNESS=1, then FITNESS=2. Resumable.
# Then: python3 docs/results/qd/cma-mae/tables.py pilot
set -euo pipefail
exec "$(dirname "$0")/pilot-arm.sh" "mae-0.1-5-f${FITNESS:-1}" --emitters 5 \
    --fitness-emitters "${FITNESS:-1}"
