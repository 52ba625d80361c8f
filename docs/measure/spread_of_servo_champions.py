"""Issue 35's robust-fitness goal, seen from the drive: do the never-stall servo champions
(docs/results/never-stall: servo joints, the S config, 120 s window, Box2D, 2 to 8
segments, 3 runs each, native numerics) hold their 60 s distance under 20 jitters of 1e-9
better than the speed-drive champions (spread_of_many_champions.py: 0 of 40 within 5 %)?

    .venv/bin/python docs/measure/spread_of_servo_champions.py   # writes its record

Each champion: 20 replays with its initial states moved by up to 1e-9, as ``replay
--jitter 1e-9`` does, in a process of its numerics' kind; spread = (max - min) / median of
the 20 distances; near: the copies within 5 % of the champion's own 60 s distance."""

from __future__ import annotations

import json
import statistics
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "docs/results/portable"))

from spread_table import spreads  # noqa: E402

RUNS = ROOT / "docs/results/never-stall"
OUT = ROOT / "docs/measure/results/spread_of_servo_champions.json"


def main() -> None:
    paths = sorted(RUNS.glob("segments-*/run-*/best.yaml"),
                   key=lambda p: (int(p.parts[-3].split("-")[1]), p.parts[-2]))
    got = spreads(paths)
    rows = [{"run": str(p.relative_to(RUNS).parent), "own_60s": got[str(p)]["own"],
             "spread_60s": got[str(p)]["relative"], "spread_20s": got[str(p)]["relative_20s"],
             "near_60s": got[str(p)]["near"]} for p in paths]
    spread = [r["spread_60s"] for r in rows]
    record = {"champions": len(rows), "jitter": 1e-9, "repeats": 20,
              "median_spread_60s": statistics.median(spread), "min_spread_60s": min(spread),
              "within_5_percent": sum(s <= 0.05 for s in spread),
              "within_10_percent": sum(s <= 0.10 for s in spread), "runs": rows}
    OUT.write_text(json.dumps(record, indent=1) + "\n")
    for r in rows:
        print(f"{r['run']}: 60 s {r['own_60s']:.1f}, spread {100 * r['spread_60s']:.1f} %, "
              f"{r['near_60s']} of 20 within 5 %")
    print(f"{record['within_5_percent']} of {len(rows)} champions spread by 5 % or less at "
          f"60 s (10 % or less: {record['within_10_percent']}); median "
          f"{100 * record['median_spread_60s']:.1f} %, least {100 * min(spread):.1f} %")


if __name__ == "__main__":
    main()
