"""What this folder's newer pilots share: a resumable run with its best replayed for 60 s,
and what a finished run measured."""

from __future__ import annotations

import json
import subprocess
from collections.abc import Sequence
from pathlib import Path

from creepture_lab.runs.run import read_history


def evolve_and_replay(out: Path, args: Sequence[str]) -> None:
    """``evolve ARGS --out OUT`` on one worker (or its resume), then the best's 60 s replay."""
    if (out / "replay.json").exists():
        return
    if (out / "checkpoint.npz").exists():
        args = ["--resume", str(out), "--workers", "1"]
    else:
        args = [*args, "--workers", "1", "--out", str(out)]
    subprocess.run(["creepture-lab", "evolve", *args], check=True, capture_output=True)
    replay = subprocess.run(["creepture-lab", "replay", str(out), "--seconds", "60", "--json"],
                            check=True, capture_output=True, text=True).stdout
    (out / "replay.json").write_text(replay)


def measured(out: Path, horizons: Sequence[int]) -> dict[str, float]:
    """The best fitness within each horizon of evaluations, and the best's 60 s distance."""
    history = read_history(out / "history.csv")
    within = {f"best@{h}": max(r.best_fitness for r in history if r.evaluations <= h)
              for h in horizons}
    distance = json.loads((out / "replay.json").read_text())["distance"]["60"]
    return {**within, "distance_60s": distance}
