"""The robust-fitness pilot's table (pilot.sh here): each variant's champions, their 60 s
distance and its spread under 20 jitters of 1e-9 (as results.md section 7 measures it),
at 20 s and 60 s, and how many of the 20 jittered copies walk within 5 % of the
champion's own 60 s distance (the spread is the range, so one outlier sets it). Writes
spreads.md and spreads.csv here.

    .venv/bin/python docs/results/portable/pilot-robust/spreads.py
"""

from __future__ import annotations

import csv
import statistics
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from spread_table import spreads  # noqa: E402

VARIANTS = {  # name: what its fitness is
    "plain": "plain, 20 s window (the paper's)",
    "plain-60s": "plain, 60 s window",
    "robust-20s-1e-6": "worst of 5, jitter 1e-6, 20 s window",
    "robust-60s": "worst of 5, jitter 1e-9, 60 s window",
    "robust-60s-k8": "worst of 8, jitter 1e-9, 60 s window (round 3)",
    "robust-60s-k4-drawn": "worst of 4, jitter 1e-9, 60 s window, copies drawn each "
                           "generation (round 4)",
    "robust-60s-k4-drawn-worst": "round 4, each elite scored by the worst of all its "
                                 "generations (round 5)",
}


def _listed(values: list[float]) -> str:
    """The median, then each value."""
    return f"{statistics.median(values):.1f} ({', '.join(f'{v:.1f}' for v in values)})"


def main() -> None:
    groups = {v: sorted((HERE / v).glob("segments-2/run-*/best.yaml")) +  # seed 3001
              sorted((HERE / v).glob("seed-*/segments-2/run-*/best.yaml")) for v in VARIANTS}
    got = spreads([p for files in groups.values() for p in files])
    table, lines = [], ["| fitness | runs | 60 s distance (each run) | spread at 60 s, % "
                        "(each run) | spread at 20 s, % | copies within 5 % at 60 s, of 20 "
                        "(each run) | of the copies its fitness did not see (each run) |",
                        "|---|---:|---|---|---:|---|---|"]
    for variant, files in groups.items():
        rows = [got[str(p)] for p in files]
        if not rows:
            continue
        for p, r in zip(files, rows):
            table.append({"variant": variant, "run": p.parent.name, "distance_60s": r["own"],
                          "spread_pct": 100 * r["relative"],
                          "spread_pct_20s": 100 * r["relative_20s"], "near": r["near"],
                          "near_unseen": r["near_unseen"], "unseen": 20 - r["seen"]})
        own = [r["own"] for r in rows]
        spread = [100 * r["relative"] for r in rows]
        spread_20 = [100 * r["relative_20s"] for r in rows]
        near = ", ".join(str(r["near"]) for r in rows)
        unseen = ", ".join(f"{r['near_unseen']} of {20 - r['seen']}" for r in rows)
        lines.append(f"| {VARIANTS[variant]} | {len(rows)} | {_listed(own)} | "
                     f"{_listed(spread)} | {statistics.median(spread_20):.1f} | {near} | "
                     f"{unseen} |")
    with open(HERE / "spreads.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, list(table[0]))
        writer.writeheader()
        writer.writerows(table)
    (HERE / "spreads.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
