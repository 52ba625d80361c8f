"""Pilot (issue 34): CMA-ES' step size and population at the "faster" goal's horizon, on the
pilot seeds the full runs leave out (9001-9003).

    .venv/bin/python docs/results/search/pilot_cma_settings.py   # resumable

Box2D, ``original``, 4 segments, portable numerics, direct genes; each run stops at the
first generation reaching 2,100 evaluations. Variants: sigma 0.3 (the default), 0.6 and
0.15 at the default population (17); and 8 and 34 genomes a generation at sigma 0.3. Runs
go to pilot-settings/<variant>/seed-S; the table to pilot-settings.md and .csv: the best
fitness within 1,000 and 2,100 evaluations."""

from __future__ import annotations

import csv
import math
import statistics
from pathlib import Path

import creepture_lab as cl
from creepture_lab.runs.run import read_history

HERE = Path(__file__).parent
OUT = HERE / "pilot-settings"
SEEDS = (9001, 9002, 9003)
BUDGET = 2100
VARIANTS = {"sigma-0.3": (0.3, 0), "sigma-0.6": (0.6, 0), "sigma-0.15": (0.15, 0),
            "pop-8": (0.3, 8), "pop-34": (0.3, 34)}


def config_for(sigma: float, population: int, seed: int) -> cl.LabConfig:
    lam = population or 4 + int(3 * math.log(8 * 8 + 4 * 8))
    return cl.load_config("original").with_overrides({
        "body.engine": "box2d", "body.segments": 4, "ga.seed": seed,
        "search.algorithm": "cma-es", "search.sigma": sigma,
        "search.cma_population": population, "ga.generations": -(-BUDGET // lam)})


def run(out: Path, config: cl.LabConfig, evaluator: cl.Evaluator) -> None:
    if (out / "best.yaml").exists() and \
            len(read_history(out / "history.csv")) >= config.ga.generations:
        return
    if (out / "checkpoint.npz").exists():
        evolution = cl.Evolution.resume(out, evaluator)
    else:
        evolution = cl.Evolution(config, evaluator, out)
    with evolution:
        evolution.run()


def best_within(history: list, evaluations: int) -> float:
    return max((r.best_fitness for r in history if r.evaluations <= evaluations),
               default=float("nan"))


def main() -> None:
    rows = []
    with cl.make_evaluator(2) as evaluator:
        for seed in SEEDS:
            for name, (sigma, population) in VARIANTS.items():
                out = OUT / name / f"seed-{seed}"
                run(out, config_for(sigma, population, seed), evaluator)
                history = read_history(out / "history.csv")
                rows.append({"variant": name, "seed": seed,
                             "best@1000": best_within(history, 1000),
                             "best@2100": best_within(history, BUDGET)})
    with open(OUT.with_suffix(".csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    lines = ["# CMA-ES settings pilot (issue 34)", "",
             "Made by `python docs/results/search/pilot_cma_settings.py`.", "",
             "| variant | " + " | ".join(f"seed {s} @2,100" for s in SEEDS) +
             " | median @1,000 | median @2,100 |", "|---|" + "---:|" * (len(SEEDS) + 2)]
    for name in VARIANTS:
        mine = [r for r in rows if r["variant"] == name]
        lines.append(f"| {name} | " + " | ".join(f"{r['best@2100']:.1f}" for r in mine) +
                     f" | {statistics.median(r['best@1000'] for r in mine):.1f}"
                     f" | {statistics.median(r['best@2100'] for r in mine):.1f} |")
    OUT.with_suffix(".md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
