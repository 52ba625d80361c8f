"""Issue 10: why the servo pays on rough ground at 4 and 6 segments and not at 2. Each
rough-evolved best of the comparison's setup (no feedback: rough/plain; the servo:
pilots/rough-servo) replayed for 60 s on its own rough ground (seed 0), on the five it
never saw (seeds 1-5) and on flat ground, second by second: how many seconds it is held
up (under HELD a second, a third of a typical flat-ground pace) and how fast it goes in
the others.
Run from the repository: python docs/results/rough_stalls.py
"""

from __future__ import annotations

import statistics
from pathlib import Path

import numpy as np
from summarize import UNSEEN  # this folder's summarize.py: the unseen terrain seeds

import creepture_lab as cl

HERE = Path(__file__).parent
SECONDS = tuple(float(t) for t in range(1, 61))
HELD = 0.5  # a second gaining less than this is "held up"


def per_second(saved: cl.SavedGenome, **overrides: object) -> np.ndarray:
    """Distance gained in each of the 60 seconds."""
    config = saved.config.with_overrides(overrides)
    ev = cl.simulate([saved.genome], config, times=SECONDS)[0]
    x = np.array([0.0] + [ev.distances[t] for t in SECONDS])
    return np.diff(x)


def main() -> None:
    print("| evolved with | segments | run | flat pace | held-up seconds: own rough, unseen "
          "(mean) | pace when not held up: own, unseen | 60 s: own, unseen |")
    print("|---|---:|---:|---:|---|---|---|")
    for name, exp in (("no feedback", "rough/plain"), ("servo", "pilots/rough-servo")):
        for best in sorted((HERE / exp).glob("segments-*/run-*/best.yaml")):
            saved = cl.load_genome(best)
            flat = per_second(saved, **{"world.terrain": "flat"})
            pace = float(flat.mean())
            rough = [per_second(saved, **{"world.terrain_seed": k}) for k in (0, *UNSEEN)]
            held = [int((r < HELD).sum()) for r in rough]
            moving = [float(r[r >= HELD].mean()) if (r >= HELD).any()
                      else 0.0 for r in rough]
            segments, run = best.parent.parent.name[9:], best.parent.name[4:]
            print(f"| {name} | {segments} | {run} | {pace:.2f} | {held[0]}, "
                  f"{statistics.mean(held[1:]):.1f} | {moving[0]:.2f}, "
                  f"{statistics.mean(moving[1:]):.2f} | {rough[0].sum():.1f}, "
                  f"{statistics.mean(r.sum() for r in rough[1:]):.1f} |")


if __name__ == "__main__":
    main()
