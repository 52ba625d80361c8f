"""Issue 35's robust-fitness goal, seen from the drive: do the never-stall servo champions
(docs/results/never-stall: servo joints, the S config, 120 s window, Box2D, 2 to 8
segments, 3 runs each, native numerics) hold their 60 s distance under 20 jitters of 1e-9
better than the speed-drive champions (spread_of_many_champions.py: 0 of 40 within 5 %)?

    .venv/bin/python docs/measure/spread_of_servo_champions.py   # writes its record

Each champion: 20 replays with its initial states moved by up to 1e-9, as ``replay
--jitter 1e-9`` does, in a process of its numerics' kind; spread = (max - min) / median of
the 20 distances; near: the copies within 5 % of the champion's own 60 s distance."""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path[:0] = [str(ROOT / "docs/results/portable"), str(ROOT / "docs/measure")]

from spread_of_many_champions import write_record  # noqa: E402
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
    for r in rows:
        print(f"{r['run']}: 60 s {r['own_60s']:.1f}, spread {100 * r['spread_60s']:.1f} %, "
              f"{r['near_60s']} of 20 within 5 %")
    write_record(OUT, rows)


if __name__ == "__main__":
    main()
