"""Issue 34's "in the lab" goal, measured (not tested): how long the lab's default run
(``serve`` with no config: the ``lab`` preset, the ``paper`` creature on pymunk, 4
segments, portable numerics, evolved by HybrID) takes, with no page open, to reach the paper
GA's 150-generation median champion fitness on ``paper`` (the median of
docs/results/pymunk-paper/runs.csv's 4-segment runs: 47.1). ``--config paper`` measures the
paper's GA, the default before (its record: default_to_good_gait-paper.json).

The lab is started as ``serve`` starts it (``LabServer``, 2 warm workers), Start is pressed
through its engine, and each generation's best and wall time (from Start) are kept until
the anchor is reached or ``--limit`` seconds pass. Seeds 1..``--seeds``.

    python docs/measure/default_to_good_gait.py [--seeds 3] [--limit 240] [--config lab]
"""

from __future__ import annotations

import argparse
import csv
import json
import statistics
import tempfile
import time
from pathlib import Path

from lab_throughput import free_port, wait

from creepture_lab import LAB_PRESET, load_config
from creepture_lab.lab.server import LabServer

ROOT = Path(__file__).resolve().parents[2]


def anchor() -> float:
    with open(ROOT / "docs/results/pymunk-paper/runs.csv") as f:
        return statistics.median(float(r["fitness"]) for r in csv.DictReader(f)
                                 if r["segments"] == "4")


def one_run(name: str, seed: int, target: float, limit: float,
            workers: int) -> dict[str, object]:
    config = load_config(name).with_overrides({"ga.seed": seed, "ga.generations": 100_000})
    with tempfile.TemporaryDirectory() as out:
        lab = LabServer(config, port=free_port(), out=out, workers=workers)
        try:
            pids = lab.engine.evaluator.worker_pids  # type: ignore[attr-defined]
            wait(lambda: len(pids()) == workers, 60, "the warm pool")
            history = lab.engine.evolution.history
            start = time.monotonic()
            lab.engine.start()
            curve: list[tuple[float, int, float]] = []
            while time.monotonic() - start < limit:
                time.sleep(0.2)
                while len(curve) < len(history):
                    row = history[len(curve)]
                    curve.append((time.monotonic() - start, row.evaluations, row.best_fitness))
                if curve and max(c[2] for c in curve) >= target:
                    break
        finally:
            lab.close()
    reached = next((c for c in curve if c[2] >= target), None)
    return {"seed": seed, "reached_s": reached[0] if reached else None,
            "reached_evaluations": reached[1] if reached else None,
            "best_at_60_s": max((c[2] for c in curve if c[0] <= 60), default=None),
            "best_at_end": max(c[2] for c in curve), "seconds": curve[-1][0],
            "evaluations": curve[-1][1], "curve": curve}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--limit", type=float, default=240.0)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--config", default=LAB_PRESET, help="a preset (default: serve's)")
    ap.add_argument("--out", help="default: docs/measure/results/default_to_good_gait.json "
                    "(-NAME.json for another preset)")
    args = ap.parse_args()
    suffix = "" if args.config == LAB_PRESET else f"-{args.config}"
    out = args.out or ROOT / f"docs/measure/results/default_to_good_gait{suffix}.json"
    target = anchor()
    runs = [one_run(args.config, seed, target, args.limit, args.workers)
            for seed in range(1, args.seeds + 1)]
    times = [r["reached_s"] if r["reached_s"] is not None else float("inf") for r in runs]
    record = {"config": args.config, "anchor_fitness": target, "limit_s": args.limit,
              "workers": args.workers,
              "median_seconds_to_anchor": statistics.median(times),
              "median_best_at_60_s": statistics.median(float(r["best_at_60_s"] or "nan")
                                                       for r in runs),
              "runs": runs}
    Path(out).write_text(json.dumps(record, indent=1) + "\n")
    for r in runs:
        print(f"seed {r['seed']}: anchor {target:.1f} reached at "
              f"{r['reached_s'] if r['reached_s'] is None else round(r['reached_s'], 1)} s "
              f"({r['reached_evaluations']} evaluations); best at 60 s {r['best_at_60_s']}")
    print(f"median time to the anchor: {record['median_seconds_to_anchor']} s")


if __name__ == "__main__":
    main()
