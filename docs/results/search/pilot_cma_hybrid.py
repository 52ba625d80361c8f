"""Pilot (issue 34): HybrID with CMA-ES. The GA's HybrID switches from wave genes to direct
genes; with CMA-ES the switch starts a direct CMA-ES whose first mean is the wave best
(``--algorithm cma-es --encoding wave --switch-after N``). Does it beat direct CMA-ES at
the GA's budget on long bodies, where the wave genes lead early?

    .venv/bin/python docs/results/search/pilot_cma_hybrid.py           # resumable
    .venv/bin/python docs/results/search/pilot_cma_hybrid.py --table   # finished runs only

Box2D, ``original``, portable numerics, pilot seeds 9001-9003 (left out of the full runs),
8 segments (6 later, if 8 says so). Two arms at 10,530 evaluations:
- ``cma-es``: direct CMA-ES (lambda 21 at 8 segments, 19 at 6), as the full runs' ``cma-es``;
- ``cma-hybrid``: 150 generations of wave CMA-ES (lambda 14: 2,100 evaluations, where the
  GA's HybrID switches), then direct CMA-ES from the wave best for the rest of the budget;
- ``cma-hybrid-sigma-0.1`` (a session later, after the full runs' 2 of 5): the same with the
  direct CMA-ES' first step 0.1 (``--switch-sigma 0.1``, the transfer experiment's
  fine-tuning step) instead of search.sigma's 0.3, which flips about 1 in 10 weights of
  the wave best in each first sample.
Runs go to pilot-cma-hybrid/segments-N/<arm>/seed-S; the table to pilot-cma-hybrid.md."""

from __future__ import annotations

import math
from pathlib import Path

from pilot_runs import evolve_and_replay, horizon_table, measured, run_pairs, write_tables

HERE = Path(__file__).parent
OUT = HERE / "pilot-cma-hybrid"
SEEDS = (9001, 9002, 9003)
SEGMENTS = (8,)  # 6 when there is time: not run yet
ARMS = ("cma-es", "cma-hybrid", "cma-hybrid-sigma-0.1")
BUDGET = 10530
WAVE_GENERATIONS = 150  # 2,100 evaluations at lambda 14
HORIZONS = (1000, 2100, 10530)


def lam(segments: int) -> int:
    """CMA-ES' default population for a whole genome of this body."""
    num = 2 * segments
    return 4 + int(3 * math.log(num * num + 4 * num))


def path(segments: int, arm: str, seed: int) -> Path:
    return OUT / f"segments-{segments}" / arm / f"seed-{seed}"


def run(segments: int, arm: str, seed: int) -> None:
    args = ["--config", "original", "--engine", "box2d", "--segments", str(segments),
            "--seed", str(seed), "--algorithm", "cma-es"]
    if arm == "cma-es":
        generations = math.ceil(BUDGET / lam(segments))
    else:
        rest = BUDGET - WAVE_GENERATIONS * 14
        generations = WAVE_GENERATIONS + math.ceil(rest / lam(segments))
        args += ["--encoding", "wave", "--wave-states", "alternate",
                 "--switch-after", str(WAVE_GENERATIONS)]
        if arm == "cma-hybrid-sigma-0.1":
            args += ["--switch-sigma", "0.1"]
    evolve_and_replay(path(segments, arm, seed), [*args, "--generations", str(generations)])


def table(rows: list[dict[str, object]]) -> list[str]:
    intro = ["# HybrID with CMA-ES (issue 34)", "",
             "Made by `python docs/results/search/pilot_cma_hybrid.py`. Box2D, `original`, "
             "pilot seeds 9001-9003. cma-hybrid: 150 generations of wave CMA-ES (2,100 "
             "evaluations, alternating states), then direct CMA-ES from the wave best.", ""]
    return horizon_table(intro, rows, ARMS, SEEDS, BUDGET, HORIZONS, SEGMENTS)


def main() -> None:
    jobs = [(g, a, s) for g in SEGMENTS for a in ARMS for s in SEEDS]
    run_pairs(run, jobs)
    rows = [{"segments": g, "arm": a, "seed": s, **measured(path(g, a, s), HORIZONS)}
            for g, a, s in jobs if (path(g, a, s) / "replay.json").exists()]
    write_tables(OUT, rows, table(rows))


if __name__ == "__main__":
    main()
