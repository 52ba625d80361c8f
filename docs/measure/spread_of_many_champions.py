"""Issue 35's robust-fitness goal asks for champions whose 60 s distance spreads by at most
5 % under 20 jitters of 1e-9. Before more searching: does any gait this body has found hold
to that? This measures the spread of every 2-segment champion of the search experiment
(docs/results/search/runs/segments-2: the GA, random sampling and CMA-ES, with and without
restarts, seeds 1-10; Box2D, ``original``, portable numerics, the plain 20 s fitness).

    .venv/bin/python docs/measure/spread_of_many_champions.py   # writes its record

Each champion: 20 replays with its initial states moved by up to 1e-9, as ``replay
--jitter 1e-9`` does; spread = (max - min) / median of the 20 distances."""

from __future__ import annotations

import json
import statistics
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "docs/results/portable"))

from spread_table import spreads  # noqa: E402

RUNS = ROOT / "docs/results/search/runs/segments-2"
OUT = ROOT / "docs/measure/results/spread_of_many_champions.json"


def main() -> None:
    paths = sorted(RUNS.glob("*/seed-*/best.yaml"))
    got = spreads(paths)
    rows = [{"run": str(p.relative_to(RUNS).parent), "median_60s": got[str(p)]["median"],
             "spread_60s": got[str(p)]["relative"], "spread_20s": got[str(p)]["relative_20s"]}
            for p in paths]
    write_record(OUT, rows)


def write_record(out: Path, rows: list[dict]) -> None:
    """The champions' rows (each with its ``spread_60s``) and their summary, to ``out``."""
    spread = [r["spread_60s"] for r in rows]
    record = {"champions": len(rows), "jitter": 1e-9, "repeats": 20,
              "median_spread_60s": statistics.median(spread), "min_spread_60s": min(spread),
              "within_5_percent": sum(s <= 0.05 for s in spread),
              "within_10_percent": sum(s <= 0.10 for s in spread), "runs": rows}
    out.write_text(json.dumps(record, indent=1) + "\n")
    print(f"{record['within_5_percent']} of {len(rows)} champions spread by 5 % or less at "
          f"60 s (10 % or less: {record['within_10_percent']}); median "
          f"{100 * record['median_spread_60s']:.1f} %, least {100 * min(spread):.1f} %")


if __name__ == "__main__":
    main()
