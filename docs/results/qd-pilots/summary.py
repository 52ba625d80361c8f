"""Issue 25's emitter pilots: each variant's last history row per seed, against the GA on
the same seed (docs/notebook.md). Usage: summary.py ROOT VARIANT... (ROOT holds
VARIANT/seed-N run directories; the GA's is ROOT/ga)."""

from __future__ import annotations

import statistics
import sys
from pathlib import Path

import creepture_lab as cl


def main(root: Path, variants: list[str]) -> None:
    first = root / "ga" if (root / "ga").exists() else root / variants[0]  # no GA: no change
    seeds = sorted(p.name for p in first.iterdir() if (p / "done").exists())
    ga = {s: cl.read_history(root / "ga" / s / "history.csv")[-1] for s in seeds
          if (root / "ga" / s / "done").exists()}
    print("| variant | " + " | ".join(f"{s}: best / cov / QD" for s in seeds) +
          " | mean change vs GA | mean coverage | mean best |")
    print("|---|" + "---|" * (len(seeds) + 3))
    if ga:
        print("| ga | " + " | ".join(f"{ga[s].best_fitness:.1f}" for s in seeds) + " | | | |")
    for v in variants:
        rows = {s: cl.read_history(root / v / s / "history.csv")[-1] for s in seeds
                if (root / v / s / "done").exists()}
        if not rows:
            continue
        assert all(r.evaluations == ga[s].evaluations for s, r in rows.items() if s in ga)
        change = f"{100 * statistics.mean(r.best_fitness / ga[s].best_fitness - 1 for s, r in rows.items()):+.0f} %" \
            if len(ga) == len(seeds) else "(no GA)"
        mean_best = statistics.mean(r.best_fitness for r in rows.values())
        cover = statistics.mean(r.coverage for r in rows.values())
        print(f"| {v} | " + " | ".join(
            f"{rows[s].best_fitness:.1f} / {100 * rows[s].coverage:.0f} % / "
            f"{rows[s].qd_score:.0f}" if s in rows else "" for s in seeds) +
            f" | {change} | {100 * cover:.0f} % | {mean_best:.1f} |")


if __name__ == "__main__":
    main(Path(sys.argv[1]), sys.argv[2:])
