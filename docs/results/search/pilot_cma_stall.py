"""Pilot (issue 34): a stricter stall test for CMA-ES' restarts (``search.stall_generations``).

The restarts' full runs (``cma-es-best``, seeds 1-10) gained on 4 seeds and lost on 6: a
restart after 79 generations with no better genome (the default test at 2 segments) throws
away distributions that were still going to improve; the runs without restarts find a better
genome after 123 to 235 such generations on 9 of 13 seeds. A longer test needs pilot seeds
whose runs stall early, and seeds 9001-9003 do not (their last gains come at generations
480 to 721 of 753). So:

1. CMA-ES without restarts on new pilot seeds 9004-9013 (the full runs' seeds 1-10 stay out).
   A seed stalls early when its run's last gain comes at generation 400 or before: a test of
   up to 250 generations then fires with at least 100 generations (1,400 evaluations) left.
2. On the seeds that stall early: restarts at the best after 79 (the default), 150 and 250
   generations with no better genome.

The rule, set before the runs: the length with the highest median best at 10,530
evaluations over the early-stalling seeds is chosen if it is ahead of no restarts on a
majority of them; it is then confirmed on seeds 1-10 beside the committed runs without
restarts and with the default test, and it is kept (as a documented option; the default
stays ``none`` unless it wins) if it is ahead of no restarts in the median and loses on at
most 2 of the 10 seeds.

    .venv/bin/python docs/results/search/pilot_cma_stall.py            # resumable
    .venv/bin/python docs/results/search/pilot_cma_stall.py --confirm  # seeds 1-10
    .venv/bin/python docs/results/search/pilot_cma_stall.py --table    # the finished runs

Box2D, ``original``, 2 segments, portable numerics, direct genes, 753 generations of 14
(10,542 evaluations), two runs at a time on one worker each. Runs go to
pilot-stall/<variant>/seed-S (the confirmation to runs/segments-2/cma-es-best-S); the table
to pilot-stall.md and .csv."""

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
OUT = HERE / "pilot-stall"
SEEDS = tuple(range(9004, 9014))
EARLY = 400  # a run whose last gain is at or before this generation stalls early
LENGTHS = (79, 150, 250)  # 79: the default test at 2 segments, 10 + ceil(30 x 32 / 14)
GENERATIONS = 753  # ceil(10,530 / 14)
HORIZONS = (2100, 10530)
CONFIRM = tuple(range(1, 11))


def run(out: Path, seed: int, stall: int | None) -> None:
    if (out / "replay.json").exists():
        return
    if (out / "checkpoint.npz").exists():
        args = ["--resume", str(out), "--workers", "1"]
    else:
        restart = ["--restart", "none"] if stall is None else \
            ["--restart", "best", "--stall-generations", str(stall)]
        args = ["--config", "original", "--engine", "box2d", "--segments", "2",
                "--algorithm", "cma-es", *restart, "--generations", str(GENERATIONS),
                "--seed", str(seed), "--workers", "1", "--out", str(out)]
    subprocess.run(["creepture-lab", "evolve", *args], check=True, capture_output=True)
    replay = subprocess.run(["creepture-lab", "replay", str(out), "--seconds", "60", "--json"],
                            check=True, capture_output=True, text=True).stdout
    (out / "replay.json").write_text(replay)


def last_gain(out: Path) -> int:
    """The generation of the run's last better genome."""
    history = read_history(out / "history.csv")
    best = max(r.best_fitness for r in history)
    return min(r.generation for r in history if r.best_fitness == best)


def row(variant: str, seed: int, out: Path) -> dict[str, object]:
    history = read_history(out / "history.csv")
    within = {h: max(r.best_fitness for r in history if r.evaluations <= h) for h in HORIZONS}
    checkpoint = out / "checkpoint.npz"  # not committed: the committed runs' count is "-"
    restarts = int(np.load(checkpoint)["restart_state"][0]) if checkpoint.exists() else "-"
    replay = json.loads((out / "replay.json").read_text())
    return {"variant": variant, "seed": seed, **{f"best@{h}": v for h, v in within.items()},
            "restarts": restarts, "last_gain": last_gain(out),
            "distance_60s": replay["distance"]["60"]}


def pool_run(jobs: list[tuple[Path, int, int | None]]) -> None:
    with ThreadPoolExecutor(2) as pool:
        list(pool.map(lambda job: run(*job), jobs))


def early_seeds() -> list[int]:
    done = [s for s in SEEDS if (OUT / "none" / f"seed-{s}" / "replay.json").exists()]
    return [s for s in done if last_gain(OUT / "none" / f"seed-{s}") <= EARLY]


def pilot_rows() -> list[dict[str, object]]:
    rows = []
    for variant in ("none", *(f"stall-{n}" for n in LENGTHS)):
        for seed in SEEDS:
            out = OUT / variant / f"seed-{seed}"
            if (out / "replay.json").exists():
                rows.append(row(variant, seed, out))
    return rows


def confirm_rows() -> list[dict[str, object]]:
    runs = HERE / "runs" / "segments-2"
    rows = []
    for variant in sorted(p.name for p in runs.glob("cma-es*")):
        for seed in CONFIRM:
            out = runs / variant / f"seed-{seed}"
            if (out / "replay.json").exists():
                rows.append(row(variant, seed, out))
    return rows


def table(rows: list[dict[str, object]], seeds: list[int], title: str) -> list[str]:
    variants = list(dict.fromkeys(str(r["variant"]) for r in rows))
    by = {(r["variant"], r["seed"]): r for r in rows}
    lines = [f"## {title}", "",
             "| variant | " + " | ".join(f"{s}" for s in seeds) +
             " | median @2,100 | median @10,530 | ahead of none | restarts | median 60 s |",
             "|---|" + "---:|" * (len(seeds) + 5)]
    for v in variants:
        mine = [by[v, s] for s in seeds if (v, s) in by]
        if len(mine) < len(seeds):
            continue
        none = [by["none" if ("none", s) in by else "cma-es", s] for s in seeds]
        ahead = sum(float(m["best@10530"]) > float(n["best@10530"]) + 1e-9  # type: ignore
                    for m, n in zip(mine, none))
        lines.append(
            f"| {v} | " + " | ".join(f"{float(r['best@10530']):.1f}" for r in mine) +  # type: ignore
            f" | {statistics.median(float(r['best@2100']) for r in mine):.1f}"  # type: ignore
            f" | {statistics.median(float(r['best@10530']) for r in mine):.1f}"  # type: ignore
            f" | {ahead} of {len(seeds)}"
            f" | {', '.join(str(r['restarts']) for r in mine)}"
            f" | {statistics.median(float(r['distance_60s']) for r in mine):.1f} |")  # type: ignore
    return lines + [""]


def main() -> None:
    if "--confirm" in sys.argv:
        chosen = int(sys.argv[sys.argv.index("--confirm") + 1])
        pool_run([(HERE / "runs" / "segments-2" / f"cma-es-best-{chosen}" / f"seed-{s}", s,
                   chosen) for s in CONFIRM])
    elif "--table" not in sys.argv:
        pool_run([(OUT / "none" / f"seed-{s}", s, None) for s in SEEDS])
        pool_run([(OUT / f"stall-{n}" / f"seed-{s}", s, n)
                  for s in early_seeds() for n in LENGTHS])
    rows = pilot_rows()
    nones = {int(r["seed"]): r for r in rows if r["variant"] == "none"}  # type: ignore
    early = early_seeds()
    lines = ["# CMA-ES' stall test pilot (issue 34)", "",
             "Made by `python docs/results/search/pilot_cma_stall.py`. 2 segments, Box2D, "
             "`original`, 10,542 evaluations; restarts at the run's best.", "",
             "Runs without restarts, the generation of their last gain (of 753): " +
             ", ".join(f"{s}: {nones[s]['last_gain']}" for s in sorted(nones)) +
             f". Stalled early (at or before {EARLY}): {', '.join(map(str, early)) or 'none'}.",
             ""]
    if early:
        lines += table(rows, early, "The early-stalling pilot seeds, best at 10,530")
    confirm = confirm_rows()
    if confirm:
        lines += table(confirm, list(CONFIRM), "Seeds 1-10, best at 10,530")
    with open(OUT.with_suffix(".csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows + confirm)
    OUT.with_suffix(".md").write_text("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
