"""Issue 35's closing pick (``creepture-lab pick``), confirmed on seeds the final-selection
pilot (final_selection.py) did not use: 3003 and 3004, 2 runs each, of round 4's fitness
(the worst of 4 copies drawn each generation, 60 s) and of the plain 60 s window, 2
segments, Box2D, 60 generations (pilot.sh's confirm rounds); and round 6, the worst of 2
drawn copies (less pressure, for the distance), and round 7, the worst of 3, on the same
seeds; and round 4 and the plain window on pymunk, 3 runs of seed 3005 at 2 and at 4
segments, and on Box2D at 4 segments; and a pilot on pymunk of a larger jitter to select
with, 1e-6, and of the worst of 8 drawn copies, each beside round 4 on seed 3006; and round
8, round 4's copies from generation 41 on, on seeds 3003 and 3004 (pilot.sh's last rounds).
For each run: ``pick`` with its defaults (the champion and the last population's 30 best,
each scored by its worst over 20 copies drawn with seed 1, jittered as the run was), then
the champion and the picked genome each replayed with 20 other copies (``replay
--jitter``'s, 1e-9, seed 0): their 60 s distance, its spread (range over median) and the
copies within 5 % of their own distance.
Writes confirm-pick.md and confirm-pick.json here.

    .venv/bin/python docs/results/portable/pilot-robust/confirm_pick.py

``pick`` reads the runs' checkpoints (not committed); its picked.yaml files are, so the
spreads can be checked with ``replay --jitter 1e-9``."""

from __future__ import annotations

import json
import statistics
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from spread_table import spreads  # noqa: E402


def _seeds(variant: str, *seeds: str) -> tuple[str, ...]:
    return tuple(f"{variant}/seed-{seed}" for seed in seeds)


# Each variant's label and its experiment folders (one segment count each).
VARIANTS = {
    "robust-60s-k4-drawn": ("worst of 4 drawn copies, 60 s (round 4)",
                            _seeds("robust-60s-k4-drawn", "3003", "3004")),
    "robust-60s-k4-late": ("worst of 4 drawn copies from generation 41, 60 s (round 8)",
                           _seeds("robust-60s-k4-late", "3003", "3004")),
    "robust-60s-k3-drawn": ("worst of 3 drawn copies, 60 s (round 7)",
                            _seeds("robust-60s-k3-drawn", "3003", "3004")),
    "robust-60s-k2-drawn": ("worst of 2 drawn copies, 60 s (round 6)",
                            _seeds("robust-60s-k2-drawn", "3003", "3004")),
    "plain-60s": ("plain, 60 s window", _seeds("plain-60s", "3003", "3004")),
    "pymunk/robust-60s-k4-drawn": ("pymunk: worst of 4 drawn copies, 60 s (round 4)",
                                   _seeds("pymunk/robust-60s-k4-drawn", "3005")),
    "pymunk/plain-60s": ("pymunk: plain, 60 s window", _seeds("pymunk/plain-60s", "3005")),
    "pymunk/robust-60s-k4-drawn/segments-4": (
        "pymunk, 4 segments: worst of 4 drawn copies, 60 s (round 4)",
        _seeds("pymunk/robust-60s-k4-drawn", "3005-segments-4")),
    "pymunk/plain-60s/segments-4": ("pymunk, 4 segments: plain, 60 s window",
                                    _seeds("pymunk/plain-60s", "3005-segments-4")),
    "pymunk/robust-60s-k4-drawn-1e-6/pilot": (
        "pymunk pilot: worst of 4 drawn copies jittered by 1e-6, 60 s (seed 3006)",
        _seeds("pymunk/robust-60s-k4-drawn-1e-6", "3006")),
    "pymunk/robust-60s-k8-drawn/pilot": (
        "pymunk pilot: worst of 8 drawn copies, 60 s (seed 3006)",
        _seeds("pymunk/robust-60s-k8-drawn", "3006")),
    "pymunk/robust-60s-k4-drawn/pilot": (
        "pymunk pilot: worst of 4 drawn copies, 60 s (round 4; seed 3006)",
        _seeds("pymunk/robust-60s-k4-drawn", "3006")),
    "robust-60s-k4-drawn/segments-4": ("4 segments: worst of 4 drawn copies, 60 s (round 4)",
                                       _seeds("robust-60s-k4-drawn", "3005-segments-4")),
    "plain-60s/segments-4": ("4 segments: plain, 60 s window",
                             _seeds("plain-60s", "3005-segments-4")),
}


def runs(experiments: tuple[str, ...]) -> list[Path]:
    return [p.parent for e in experiments for p in
            sorted((HERE / e).glob("segments-*/run-*/replay.json"))]


def picked(run: Path) -> Path:
    """The run's picked.yaml, made by the command if it is not there yet."""
    path = run / "picked.yaml"
    if not path.exists():
        with open(run / "pick.json", "w") as out:
            subprocess.run(["creepture-lab", "pick", str(run), "--workers", "2", "--json"],
                           check=True, stdout=out)
    return path


def _cell(r: dict) -> str:
    return f"{r['own']:.1f}, {100 * r['relative']:.1f}, {r['near']}/20"


def main() -> None:
    jobs = [(v, run) for v, (_, where) in VARIANTS.items() for run in runs(where)]
    files = [f for _, run in jobs for f in (run / "best.yaml", picked(run))]
    got = spreads(files)
    rows, lines = [], ["| fitness | run | champion: 60 s, spread %, near | picked (from): "
                       "60 s, spread %, near |", "|---|---|---|---|"]
    for variant, run in jobs:
        champion, chosen = got[str(run / "best.yaml")], got[str(run / "picked.yaml")]
        source = json.loads((run / "pick.json").read_text())["picked"] \
            if (run / "pick.json").exists() else "?"
        rows.append({"variant": variant, "run": str(run.relative_to(HERE)), "from": source,
                     "champion": champion, "picked": chosen})
        lines.append(f"| {variant} | {run.relative_to(run.parents[2])} | {_cell(champion)} | "
                     f"({source}) {_cell(chosen)} |")
    lines += ["", "| fitness | runs | champion: 60 s, spread % (median) | picked: 60 s, "
              "spread % (median) | picked within 5 % |", "|---|---:|---|---|---:|"]
    for variant, (name, _) in VARIANTS.items():
        mine = [r for r in rows if r["variant"] == variant]
        if not mine:
            continue

        def med(who: str, key: str, scale: float = 1.0, rows: list = mine) -> float:
            return statistics.median(scale * r[who][key] for r in rows)
        held = sum(r["picked"]["relative"] <= 0.05 for r in mine)
        lines.append(f"| {name} | {len(mine)} | {med('champion', 'own'):.1f}, "
                     f"{med('champion', 'relative', 100):.1f} | {med('picked', 'own'):.1f}, "
                     f"{med('picked', 'relative', 100):.1f} | {held} of {len(mine)} |")
    (HERE / "confirm-pick.json").write_text(json.dumps(rows, indent=1) + "\n")
    (HERE / "confirm-pick.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
