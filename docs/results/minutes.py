"""A best genome replayed to 300 s on flat ground, minute by minute: how far it went, each
joint's mean angle and swing, and the CPGs' rhythm (upward zero crossings per second).

    python docs/results/minutes.py docs/results/pilots/never-stall-G/segments-2/run-2/best.yaml
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

import creepture_lab as cl


def recorded(path: str | Path, seconds: float = 300.0) -> tuple[cl.LabConfig, cl.Evaluation]:
    """A best replayed on its own config to ``seconds``, every tick recorded, with its
    distance at every whole minute; and the config it ran under."""
    saved = cl.load_genome(path)
    config = saved.config.with_overrides({"fitness.seconds": seconds, "fitness.windows": 1})
    ev = cl.simulate([saved.genome], config, times=tuple(np.arange(60.0, seconds + 1, 60.0)),
                     record=True)[0]
    assert ev.joint_angles is not None and ev.outputs is not None
    return config, ev


def minutes(path: str, seconds: float = 300.0) -> None:
    config, ev = recorded(path, seconds)
    assert ev.joint_angles is not None and ev.outputs is not None
    per = round(60.0 / config.world.step)
    print(f"{path}\n| minute | distance | mean angle per joint (°) | swing per joint (°) "
          "| crossings / s |\n|---:|---:|---|---|---|")
    previous = 0.0
    for k, t in enumerate(sorted(ev.distances)):
        angles = np.degrees(ev.joint_angles[k * per:(k + 1) * per])
        out = ev.outputs[k * per:(k + 1) * per]
        crossings = ((out[1:] > 0) & (out[:-1] <= 0)).sum(axis=0) / 60.0
        print(f"| {k + 1} | {ev.distances[t] - previous:.1f} | "
              f"{', '.join(f'{a:.0f}' for a in angles.mean(axis=0))} | "
              f"{', '.join(f'{a:.0f}' for a in np.ptp(angles, axis=0))} | "
              f"{', '.join(f'{c:.2f}' for c in crossings)} |")
        previous = ev.distances[t]


if __name__ == "__main__":
    for arg in sys.argv[1:]:
        minutes(arg)
