"""Pilot (issue 34): CMA-ES restarts at the GA's budget, on the pilot seeds the full runs
leave out (9001-9003). At 2 segments every full CMA-ES run had stopped improving by about
2,100 evaluations (step 0.002 by the end): does starting again use the rest of the budget?

    .venv/bin/python docs/results/search/pilot_cma_restarts.py   # resumable
    .venv/bin/python docs/results/search/pilot_cma_restarts.py --table   # the finished runs

Box2D, ``original``, 2 segments, portable numerics, direct genes, 753 generations of 14
(10,542 evaluations). Variants: ``search.restart`` none, random and best. Two runs at a time
on one worker each (a seed gives one run on any number of workers). Runs go to
pilot-restarts/<variant>/seed-S; the table to pilot-restarts.md and .csv: the best fitness
within 2,100 and 10,530 evaluations, the restarts, and the best's 60 s distance."""

from __future__ import annotations

import csv
import json
import statistics
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

from creepture_lab.runs.run import read_history

HERE = Path(__file__).parent
OUT = HERE / "pilot-restarts"
SEEDS = (9001, 9002, 9003)
VARIANTS = ("none", "random", "best")
GENERATIONS = 753  # ceil(10,530 / 14)
HORIZONS = (2100, 10530)


def run(out: Path, restart: str, seed: int) -> None:
    if (out / "replay.json").exists():
        return
    if (out / "checkpoint.npz").exists():
        args = ["--resume", str(out), "--workers", "1"]
    else:
        args = ["--config", "original", "--engine", "box2d", "--segments", "2",
                "--algorithm", "cma-es", "--restart", restart, "--generations",
                str(GENERATIONS), "--seed", str(seed), "--workers", "1", "--out", str(out)]
    subprocess.run(["creepture-lab", "evolve", *args], check=True, capture_output=True)
    replay = subprocess.run(["creepture-lab", "replay", str(out), "--seconds", "60", "--json"],
                            check=True, capture_output=True, text=True).stdout
    (out / "replay.json").write_text(replay)


def row(variant: str, seed: int) -> dict[str, object]:
    out = OUT / variant / f"seed-{seed}"
    history = read_history(out / "history.csv")
    within = {h: max(r.best_fitness for r in history if r.evaluations <= h) for h in HORIZONS}
    restarts = int(np.load(out / "checkpoint.npz")["restart_state"][0])
    replay = json.loads((out / "replay.json").read_text())
    return {"variant": variant, "seed": seed, **{f"best@{h}": v for h, v in within.items()},
            "restarts": restarts, "distance_60s": replay["distance"]["60"]}


def main() -> None:
    jobs = [(v, s) for s in SEEDS for v in VARIANTS]
    if "--table" not in sys.argv:  # --table: the table of the runs finished so far
        with ThreadPoolExecutor(2) as pool:
            list(pool.map(lambda job: run(OUT / job[0] / f"seed-{job[1]}", *job), jobs))
    rows = [row(v, s) for v, s in jobs if (OUT / v / f"seed-{s}" / "replay.json").exists()]
    with open(OUT.with_suffix(".csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    lines = ["# CMA-ES restarts pilot (issue 34)", "",
             "Made by `python docs/results/search/pilot_cma_restarts.py`. 2 segments, Box2D, "
             "`original`, 10,542 evaluations.", "",
             "| restart | " + " | ".join(f"seed {s} @10,530" for s in SEEDS) +
             " | median @2,100 | median @10,530 | restarts | median 60 s distance |",
             "|---|" + "---:|" * (len(SEEDS) + 4)]
    for variant in VARIANTS:
        mine = [r for r in rows if r["variant"] == variant]
        if not mine:
            continue
        lines.append(
            f"| {variant} | " + " | ".join(f"{r['best@10530']:.1f}" for r in mine) +
            f" | {statistics.median(r['best@2100'] for r in mine):.1f}"
            f" | {statistics.median(r['best@10530'] for r in mine):.1f}"
            f" | {', '.join(str(r['restarts']) for r in mine)}"
            f" | {statistics.median(r['distance_60s'] for r in mine):.1f} |")
    OUT.with_suffix(".md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
