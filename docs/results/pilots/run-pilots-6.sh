#!/usr/bin/env bash
# Issue 10's never-stall pilots, sixth round: search diversity, for S's 2-segment shortfall
# at one minute (172.8 against Table 3's 185; the GA settles by generation 45-75), on S's
# 2-segment seeds, each best replayed to 600 s: W, five times the mutation rate (0.05); X,
# W with the paper's state mutation (+-0.1). Side by side, one worker each: the fifth
# round's command with these two pilots.
set -euo pipefail
pilots=("$@"); [ ${#pilots[@]} -gt 0 ] || pilots=(W X)
exec "$(dirname "$0")/run-pilots-5.sh" "${pilots[@]}"
