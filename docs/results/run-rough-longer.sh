#!/usr/bin/env bash
# Issue 10: does a deficit on rough ground close with more generations? The rough
# comparison's 2-segment runs (docs/results/rough/, 60 generations) and the servo's on the
# same seeds (docs/results/pilots/rough-servo/) copied to docs/results/rough-120/ and
# continued from their checkpoints to 120 generations. `run-rough-longer.sh servo` runs the
# servo's alone (a later session than plain and feedback; it ran with --workers 1 beside the
# pilots, which gives the same runs). Resumable: a run already at 120 generations is left
# as it is.
set -euo pipefail
cd "$(dirname "$0")/../.."
variants=("$@"); [ ${#variants[@]} -gt 0 ] || variants=(plain feedback servo)
for v in "${variants[@]}"; do
  case $v in
    servo) from=docs/results/pilots/rough-servo ;;
    *) from=docs/results/rough/$v ;;
  esac
  for r in 1 2 3; do
    src=$from/segments-2/run-$r
    dst=docs/results/rough-120/$v/segments-2/run-$r
    if [ ! -d "$dst" ]; then
      mkdir -p "$(dirname "$dst")"
      cp -r "$src" "$dst"
      rm -f "$dst/replay.json"
    fi
    creepture-lab evolve --resume "$dst" --generations 120 --workers 2
  done
done
