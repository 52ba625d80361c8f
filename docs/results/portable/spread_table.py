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
def _group(folder: Path, segments: int) -> list[Path]:
    return sorted(folder.glob(f"segments-{segments}/run-*/best.yaml"))


GROUPS = {  # name: (engine, the champions' best.yaml files)
    **{f"{s} segments: today's, box2d-original (Table 3, 150 generations)":
       ("box2d", _group(RESULTS / "box2d-original", s)) for s in (2, 4)},
    **{f"{s} segments: today's, pymunk-paper (150 generations)":
       ("pymunk", _group(RESULTS / "pymunk-paper", s)) for s in (2, 4)},
    **{f"{s} segments: {kind} fitness, {engine}, portable (60 generations)":
       (engine, _group(HERE / f"{kind}-{engine}", s))
       for s in (2, 4) for engine in ("box2d", "pymunk") for kind in ("plain", "robust")},
}
SPREAD = """
import json, sys
from creepture_lab import jitter_spread, load_genome, simulate
out = []
for path in json.loads(sys.stdin.read()):
    saved = load_genome(path)
    s20, s60 = jitter_spread(saved.genome, saved.config, 1e-9, 20, (20.0, 60.0))
    # the same 20 copies: how many walk within 5 % of the genome's own 60 s distance
    copies = simulate(saved.genome.jittered(1e-9, 20),
                      saved.config.with_value("fitness.jitters", 0), (60.0,))
    near = [abs(c.distances[60.0] - s60.own) <= 0.05 * abs(s60.own) for c in copies]
    # a robust fitness with fixed copies was scored on the first of these very copies
    fit = saved.config.fitness
    seen = fit.jitters if (fit.jitter_draw, fit.jitter_seed, fit.jitter) == \
        ("fixed", 0, 1e-9) else 0
    out.append({"path": path, **s60.to_dict(), "relative_20s": s20.relative,
                "near": sum(near), "seen": seen, "near_unseen": sum(near[seen:])})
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
            table.append({"group": name, "engine": engine,
                          "run": f"{p.parent.parent.name}/{p.parent.name}",
                          "distance_60s": r["own"], "median": r["median"], "low": r["low"],
                          "high": r["high"], "spread": r["width"],
                          "spread_pct": 100 * r["relative"],
                          "spread_pct_20s": 100 * r["relative_20s"]})
        if rows:
            summary.append((name, len(rows), statistics.median(r["own"] for r in rows),
                            statistics.median(100 * r["relative"] for r in rows),
                            statistics.median(100 * r["relative_20s"] for r in rows)))
    with open(HERE / "spread.csv", "w", newline="") as f:
        w = csv.DictWriter(f, list(table[0]))
        w.writeheader()
        w.writerows(table)
    lines = ["| champions | runs | median 60 s distance | spread at 60 s, % | spread at 20 s "
             "(the fitness window), % |", "|---|---:|---:|---:|---:|"]
    lines += [f"| {n} | {k} | {d:.1f} | {s:.1f} | {s20:.1f} |" for n, k, d, s, s20 in summary]
    (HERE / "spread.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
