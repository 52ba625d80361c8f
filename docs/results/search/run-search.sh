#!/usr/bin/env bash
# Issue 34: the searches at the paper GA's budget (10,530 evaluations: 100 + 149 x 70),
# Box2D with `original`, portable numerics. Resumable: rerunning skips finished runs and
# continues the one in progress. Seeds 9001-9003 were the library pilot's
# (pilot_cma_libraries.py): left out here.
#   SEGMENTS="4" SEEDS="1 2 3" SEARCHES="ga random cma-es ga-wave cma-es-wave" run-search.sh
# (and cma-es-best: CMA-ES with search.restart best, the restarts pilot's choice; and
# ga-wave-alternate: the GA on wave genes whose states alternate, the wave pilot's choice;
# ga-hybrid: those wave genes for 30 generations, then direct genes, the population carried
# (genome.switch_after), the HybrID pilot's choice: pilot_hybrid.py; ga-hybrid-best: the
# same switch to fresh genomes and the wave best, genome.switch_from best, the pilot's
# "from the best" arm; cma-es-hybrid: wave CMA-ES for 150 generations, 2,100 evaluations,
# then direct CMA-ES from the wave best, pilot_cma_hybrid.py's arm; cma-es-hybrid-sigma-S:
# the same with the direct CMA-ES' first step S, genome.switch_sigma)
set -euo pipefail
cd "$(dirname "$0")/../../.."
OUT=docs/results/search/runs
BUDGET=10530
for segments in ${SEGMENTS:-4}; do
for seed in ${SEEDS:-1 2 3}; do
for search in ${SEARCHES:-ga random cma-es ga-wave cma-es-wave}; do
  base=$search; step=()  # cma-es-hybrid-sigma-S: cma-es-hybrid with --switch-sigma S
  if [[ $search == *-sigma-* ]]; then base=${search%-sigma-*}; step=(--switch-sigma ${search##*-sigma-}); fi
  # ga-wave: the wave genes' first rule, linear; ga-wave-alternate: alternating initial
  # states (pilot_wave_states.py), the default since 2026-12-24
  states=(--wave-states linear); [[ $base == *-alternate ]] && states=(--wave-states alternate)
  switch=()
  if [[ $base == *-hybrid || $base == *-hybrid-best ]]; then
    states=(--wave-states alternate); switch=(--switch-after 30)
    [[ $base == *-best ]] && switch+=(--switch-from best)
  fi
  if [[ $base == cma-es-hybrid ]]; then switch=(--switch-after 150); fi
  algorithm=${base%-hybrid-best}; algorithm=${algorithm%-alternate}
  algorithm=${algorithm%-wave}; algorithm=${algorithm%-hybrid}
  encoding=direct; [[ $base == *-wave* || $base == *-hybrid* ]] && encoding=wave
  restart=()  # cma-es-best: CMA-ES restarting at the run's best when it stalls
  if [[ $algorithm == cma-es-best ]]; then algorithm=cma-es; restart=(--restart best); fi
  genes=$(( segments * 2 ))
  [[ $encoding == wave ]] && genes=4  # CMA-ES' population; the GA's is 100
  case $algorithm in
    cma-es) lambda=$(python3 -c "import math; n=$genes*$genes+4*$genes; print(4+int(3*math.log(n)))")
            generations=$(( (BUDGET + lambda - 1) / lambda ))
            if [[ $base == cma-es-hybrid ]]; then  # 150 of lambda 14, then whole genomes
              lambda=$(python3 -c "import math; n=$(( segments * 2 )); print(4+int(3*math.log(n*n+4*n)))")
              generations=$(( 150 + (BUDGET - 2100 + lambda - 1) / lambda ))
            fi;;
    *) generations=150;;
  esac
  out=$OUT/segments-$segments/$search/seed-$seed
  if [[ -f $out/best.yaml && $(($(wc -l < $out/history.csv) - 1)) -ge $generations ]]; then
    continue
  fi
  if [[ -f $out/checkpoint.npz ]]; then
    creepture-lab evolve --resume $out --workers 2
  else
    creepture-lab evolve --config original --engine box2d --segments $segments \
        --algorithm $algorithm "${restart[@]}" --encoding $encoding "${states[@]}" "${switch[@]}" "${step[@]}" \
        --generations $generations --seed $seed \
        --workers 2 --out $out
  fi
  creepture-lab replay $out --seconds 20 60 --json > $out/replay.json
done
done
done
