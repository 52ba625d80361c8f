"""Issue 9's measurement: the population view's cost. A lab evolving 4 segments, population
100, on 2 workers; windows with the whole population shown and windows with the best only,
alternated (so slow drifts of the machine fall on both); frames pushed per second (server
side) and the GA's evaluations per second (per generation, medians).

    python docs/measure/population_view.py [--windows 3] [--seconds 40] [--out FILE.json]
"""

from __future__ import annotations

import argparse
import json
import statistics
import tempfile
import time

import creepture_lab as cl
from creepture_lab.lab.server import LabServer


def generation_rates(engine: cl.LabRunner, seconds: float) -> list[float]:
    start = len(engine.snapshot().history)
    time.sleep(seconds)
    h = engine.snapshot().history
    return [(b.evaluations - a.evaluations) / max(b.wall_seconds - a.wall_seconds, 1e-9)
            for a, b in zip(h[max(start, 1) - 1:-1], h[max(start, 1):])]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--windows", type=int, default=3)
    parser.add_argument("--seconds", type=float, default=40.0)
    parser.add_argument("--out", default=None)
    args = parser.parse_args()
    config = cl.LabConfig().with_value("ga.generations", 100_000)
    lab = LabServer(config, port=0, out=tempfile.mkdtemp(), workers=2)
    try:
        lab.engine.start()
        while lab.engine.status.generation < 3:
            time.sleep(0.5)
        pb = lab.lab.playback
        result: dict[str, list[float]] = {"on_fps": [], "off_fps": [], "on_evals": [],
                                          "off_evals": []}
        for _ in range(args.windows):
            for mode in ("off", "on"):
                if mode == "on":
                    pb.show_population()
                    while not lab.lab.scene.grid:
                        time.sleep(0.2)
                else:
                    pb.show_mode.value = "best so far"
                    pb.refresh()
                    while lab.lab.scene.grid:
                        time.sleep(0.2)
                frames, t0 = pb.playback.frames_shown, time.monotonic()
                rates = generation_rates(lab.engine, args.seconds)
                fps = (pb.playback.frames_shown - frames) / (time.monotonic() - t0)
                result[f"{mode}_fps"].append(fps)
                result[f"{mode}_evals"] += rates
                print(f"{mode}: {fps:.1f} frames/s, {statistics.median(rates):.1f} evals/s "
                      f"({len(rates)} generations)", flush=True)
        summary = {k: statistics.median(v) for k, v in result.items()}
        summary["evals_change"] = summary["on_evals"] / summary["off_evals"] - 1
        summary["creatures_shown"] = lab.lab.scene.count
        print(json.dumps(summary, indent=1))
        if args.out:
            with open(args.out, "w") as f:
                json.dump({"summary": summary, "samples": result}, f, indent=1)
    finally:
        lab.close()


if __name__ == "__main__":
    main()
