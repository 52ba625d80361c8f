"""Pilot (issue 34, "faster to a good gait"): the paper's GA with a smaller population. At
2,100 evaluations the paper's population of 100 has had 30 generations; a population of 20
has had 150. Does the GA get further within the goal's horizon when it gets more generations?

    .venv/bin/python docs/results/search/pilot_ga_population.py           # resumable
    .venv/bin/python docs/results/search/pilot_ga_population.py --table   # finished runs only

Box2D, ``original``, 4 segments, portable numerics, direct genes, the pilot seeds the full
runs leave out (9001-9003). Elites stay 30 % of the population, as Table 2's 30 of 100.
Generations are set so that each run spends just over 2,100 evaluations (elites are not
evaluated again: population + (population - elites) x (generations - 1)). Two runs at a
time on one worker each. Runs go to pilot-ga-population/pop-P/seed-S; the table to
pilot-ga-population.md and .csv: the best fitness within 1,000 and 2,100 evaluations, and
the best's 60 s distance."""

from __future__ import annotations

import math
from pathlib import Path

from pilot_runs import cells, evolve_and_replay, measured, run_pairs, write_tables

HERE = Path(__file__).parent
OUT = HERE / "pilot-ga-population"
SEEDS = (9001, 9002, 9003)
POPULATIONS = (100, 40, 20, 10)
BUDGET = 2100
HORIZONS = (1000, 2100)
ANCHOR = 59.1  # the paper GA's median 150-generation champion at 4 segments (results.md 7)


def generations(population: int) -> int:
    elites = round(0.3 * population)
    return 1 + math.ceil((BUDGET - population) / (population - elites))


def run(population: int, seed: int) -> None:
    evolve_and_replay(OUT / f"pop-{population}" / f"seed-{seed}", [
        "--config", "original", "--engine", "box2d", "--segments", "4",
        "--population", str(population), "--elites", str(round(0.3 * population)),
        "--generations", str(generations(population)), "--seed", str(seed)])


def row(population: int, seed: int) -> dict[str, object]:
    out = OUT / f"pop-{population}" / f"seed-{seed}"
    return {"population": population, "seed": seed, **measured(out, HORIZONS)}


def table(rows: list[dict[str, object]]) -> list[str]:
    lines = ["# The GA with a smaller population (issue 34)", "",
             "Made by `python docs/results/search/pilot_ga_population.py`. 4 segments, Box2D, "
             f"`original`, about {BUDGET:,} evaluations, elites 30 % of the population. "
             f"The goal's anchor: {ANCHOR} within 2,100 evaluations.", "",
             "| population | generations | " +
             " | ".join(f"seed {s} @2,100" for s in SEEDS) +
             " | median @1,000 | median @2,100 | median 60 s distance |",
             "|---:|---:|" + "---:|" * (len(SEEDS) + 3)]
    for population in POPULATIONS:
        mine = [r for r in rows if r["population"] == population]
        if len(mine) < len(SEEDS):
            continue
        lines.append(f"| {population} | {generations(population)} | {cells(mine)} |")
    return lines


def main() -> None:
    jobs = [(p, s) for s in SEEDS for p in POPULATIONS]
    run_pairs(run, jobs)
    rows = [row(p, s) for p, s in jobs
            if (OUT / f"pop-{p}" / f"seed-{s}" / "replay.json").exists()]
    write_tables(OUT, rows, table(rows))


if __name__ == "__main__":
    main()
