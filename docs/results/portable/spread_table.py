"""The 60 s distance spread of champions under 20 jitters of 1e-9 (issue 35): today's
(Table 3's, native numerics) and those evolved under portable numerics with the plain and the
robust fitness at the same budget. Writes spread.csv and spread.md here.

    python docs/results/portable/spread_table.py

Each champion is replayed in a process of its numerics' kind, as ``creepture-lab replay``
would (native: libm as the CPU picks it; portable: pinned)."""

from __future__ import annotations

import csv
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path

from creepture_lab.model.genome import load_genome
from creepture_lab.runs.pinning import pinned_environ, unpinned_environ

HERE = Path(__file__).resolve().parent
RESULTS = HERE.parent
BESTS = "segments-2/run-*/best.yaml"


def _group(folder: Path) -> list[Path]:
    return sorted(folder.glob(BESTS))


GROUPS = {  # name: (engine, the champions' best.yaml files)
    "today's: box2d-original (Table 3)": ("box2d", _group(RESULTS / "box2d-original")),
    "today's: pymunk-paper": ("pymunk", _group(RESULTS / "pymunk-paper")),
    **{f"{kind} fitness, {engine}, portable": (engine, _group(HERE / f"{kind}-{engine}"))
       for engine in ("box2d", "pymunk") for kind in ("plain", "robust")},
}
SPREAD = """
import json, sys
from creepture_lab import jitter_spread, load_genome
out = []
for path in json.loads(sys.stdin.read()):
    saved = load_genome(path)
    s = jitter_spread(saved.genome, saved.config, 1e-9, 20, (60.0,))[0]
    out.append({"path": path, **s.to_dict()})
print(json.dumps(out))
"""


def spreads(paths: list[Path]) -> dict[str, dict]:
    by_kind: dict[str, list[str]] = {}
    for p in paths:
        by_kind.setdefault(load_genome(p).config.world.numerics, []).append(str(p))
    rows = {}
    for numerics, group in by_kind.items():
        env = (pinned_environ if numerics == "portable" else unpinned_environ)(os.environ)
        proc = subprocess.run([sys.executable, "-c", SPREAD], input=json.dumps(group), env=env,
                              capture_output=True, text=True, check=True)
        rows.update({r["path"]: r for r in json.loads(proc.stdout)})
    return rows


def main() -> None:
    paths = [p for _, files in GROUPS.values() for p in files]
    got = spreads(paths)
    table, summary = [], []
    for name, (engine, files) in GROUPS.items():
        rows = [got[str(p)] for p in files]
        for p, r in zip(files, rows):
            table.append({"group": name, "engine": engine, "run": p.parent.name,
                          "distance_60s": r["own"], "median": r["median"], "low": r["low"],
                          "high": r["high"], "spread": r["width"],
                          "spread_pct": 100 * r["relative"]})
        if rows:
            summary.append((name, len(rows), statistics.median(r["own"] for r in rows),
                            statistics.median(100 * r["relative"] for r in rows)))
    with open(HERE / "spread.csv", "w", newline="") as f:
        w = csv.DictWriter(f, list(table[0]))
        w.writeheader()
        w.writerows(table)
    lines = ["| champions (2 segments) | runs | median 60 s distance | median spread, % of "
             "the median distance |", "|---|---:|---:|---:|"]
    lines += [f"| {n} | {k} | {d:.1f} | {s:.1f} |" for n, k, d, s in summary]
    (HERE / "spread.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
