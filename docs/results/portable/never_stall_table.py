"""The never-stall servo runs (the S config, Box2D, 120 s window) under portable numerics
beside the same runs under the machine's own numerics (docs/results/never-stall): per run,
its fitness, 60, 120 and 300 s distances and d300 / d60 in both, and whether the portable run is
the native one to the last digit. Reads the two experiments' runs.csv; writes
never-stall/compare.md here.

    .venv/bin/python docs/results/portable/never_stall_table.py
"""

from __future__ import annotations

import csv
import statistics
from pathlib import Path

HERE = Path(__file__).resolve().parent
NATIVE = HERE.parent / "never-stall" / "runs.csv"
PORTABLE = HERE / "never-stall" / "runs.csv"


def _rows(path: Path) -> dict[tuple[int, int], dict[str, float]]:
    with open(path) as f:
        return {(int(r["segments"]), int(r["run"])): {k: float(v) for k, v in r.items()}
                for r in csv.DictReader(f)}


def _ratio(row: dict[str, float]) -> float:
    return row["d300"] / row["d60"]


def main() -> None:
    native, portable = _rows(NATIVE), _rows(PORTABLE)
    lines = ["| segments | run | fitness: native, portable | 60 s: native, portable | "
             "120 s: native, portable | 300 s: native, portable | d300 / d60: native, portable | "
             "the same run |", "|---:|---:|---|---|---|---|---|---|"]
    for key in sorted(portable):
        n, p = native[key], portable[key]
        same = "yes" if n["fitness"] == p["fitness"] else "no"
        lines.append(f"| {key[0]} | {key[1]} | {n['fitness']:.1f}, {p['fitness']:.1f} | "
                     f"{n['d60']:.1f}, {p['d60']:.1f} | {n['d120']:.1f}, {p['d120']:.1f} | "
                     f"{n['d300']:.1f}, {p['d300']:.1f} | "
                     f"{_ratio(n):.2f}, {_ratio(p):.2f} | {same} |")
    lines += ["", "| segments | runs | 60 s: native, portable (median) | d300 / d60 >= 4.0: "
              "native, portable |", "|---:|---:|---|---|"]
    for s in sorted({k[0] for k in portable}):
        keys = [k for k in portable if k[0] == s]

        def med(rows: dict, key: str, keys: list = keys) -> float:
            return statistics.median(rows[k][key] for k in keys)
        held = [sum(_ratio(rows[k]) >= 4.0 for k in keys) for rows in (native, portable)]
        lines.append(f"| {s} | {len(keys)} | {med(native, 'd60'):.1f}, "
                     f"{med(portable, 'd60'):.1f} | {held[0]} of {len(keys)}, "
                     f"{held[1]} of {len(keys)} |")
    (HERE / "never-stall" / "compare.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
