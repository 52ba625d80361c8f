"""What this folder's newer pilots share: a resumable run with its best replayed for 60 s,
and what a finished run measured."""

from __future__ import annotations

import csv
import json
import statistics
import subprocess
import sys
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

from creepture_lab.runs.run import read_history


def evolve_and_replay(out: Path, args: Sequence[str]) -> None:
    """``evolve ARGS --out OUT`` on one worker (or its resume), then the best's 60 s replay."""
    if (out / "replay.json").exists():
        return
    if (out / "checkpoint.npz").exists():
        args = ["--resume", str(out), "--workers", "1"]
    else:
        args = [*args, "--workers", "1", "--out", str(out)]
    subprocess.run(["creepture-lab", "evolve", *args], check=True, capture_output=True)
    replay = subprocess.run(["creepture-lab", "replay", str(out), "--seconds", "60", "--json"],
                            check=True, capture_output=True, text=True).stdout
    (out / "replay.json").write_text(replay)


def distance_60s(out: Path) -> float:
    """The 60 s distance of a finished run's best (its replay.json)."""
    return float(json.loads((out / "replay.json").read_text())["distance"]["60"])


def measured(out: Path, horizons: Sequence[int]) -> dict[str, float]:
    """The best fitness within each horizon of evaluations, and the best's 60 s distance."""
    history = read_history(out / "history.csv")
    within = {f"best@{h}": max(r.best_fitness for r in history if r.evaluations <= h)
              for h in horizons}
    return {**within, "distance_60s": distance_60s(out)}


def run_pairs(run: Callable[..., None], jobs: Sequence[tuple[Any, ...]]) -> None:
    """Each job's run, two at a time (on one worker each: a seed gives one run on any)."""
    if "--table" in sys.argv:  # --table: only the table of the runs finished so far
        return
    with ThreadPoolExecutor(2) as pool:
        list(pool.map(lambda job: run(*job), jobs))


def write_tables(out: Path, rows: list[dict[str, Any]], lines: list[str]) -> None:
    """The rows to OUT.csv and the Markdown table to OUT.md, which is printed too."""
    with open(out.with_suffix(".csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    out.with_suffix(".md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


def cells(runs: Sequence[dict[str, Any]]) -> str:
    """A table row's numbers: each run's best within 2,100 evaluations, then the medians of
    the best within 1,000 and 2,100 and of the 60 s distance."""
    def median(key: str) -> str:
        return f"{statistics.median(float(r[key]) for r in runs):.1f}"

    return " | ".join([*(f"{float(r['best@2100']):.1f}" for r in runs), median("best@1000"),
                       median("best@2100"), median("distance_60s")])


def horizon_cells(runs: Sequence[dict[str, Any]], each: int,
                  horizons: Sequence[int]) -> str:
    """A table row's numbers: each run's best within ``each`` evaluations, then the medians
    of the best within each horizon and of the 60 s distance."""
    def median(key: str) -> str:
        return f"{statistics.median(float(r[key]) for r in runs):.1f}"

    return " | ".join([*(f"{float(r[f'best@{each}']):.1f}" for r in runs),
                       *(median(f"best@{h}") for h in horizons), median("distance_60s")])


def horizon_table(intro: list[str], rows: Sequence[dict[str, Any]], arms: Sequence[str],
                  seeds: Sequence[int], each: int, horizons: Sequence[int],
                  segments: Sequence[int] = ()) -> list[str]:
    """A pilot's table: a row per arm (per body length, if ``segments``) whose seeds are
    all finished, each seed's best within ``each`` evaluations, then the medians."""
    lead = "| segments | arm | " if segments else "| arm | "
    lines = [*intro, lead + " | ".join(f"seed {s} @{each:,}" for s in seeds) + " | " +
             " | ".join(f"median @{h:,}" for h in horizons) + " | median 60 s distance |",
             ("|---:|---|" if segments else "|---|") + "---:|" * (len(seeds) +
                                                               len(horizons) + 1)]
    for length in segments or (None,):
        for arm in arms:
            mine = [r for r in rows if r["arm"] == arm and r.get("segments") == length]
            if len(mine) == len(seeds):
                cells = horizon_cells(mine, each, horizons)
                lines.append(f"| {length} | {arm} | {cells} |" if segments else
                             f"| {arm} | {cells} |")
    return lines
