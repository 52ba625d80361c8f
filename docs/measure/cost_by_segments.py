"""How an evaluation's cost grows with the creature: ms per 20 s evaluation on one worker, and
each engine's physics floor, for 2, 4, 6 and 8 segments (``creepture-lab bench``'s figures,
population 100), as a table and a plot.

    python docs/measure/cost_by_segments.py [--repeats 3] [--population 100] [--out FILE.json]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from creepture_lab import run_bench

HERE = Path(__file__).resolve().parent
SEGMENTS = (2, 4, 6, 8)
ENGINES = ("pymunk", "box2d")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--population", type=int, default=100)
    ap.add_argument("--out", default=str(HERE / "results" / "cost_by_segments.json"))
    ap.add_argument("--plot", default=str(HERE.parent / "images" / "cost-by-segments.png"))
    args = ap.parse_args()
    rows = []
    for segments in SEGMENTS:
        for engine in ENGINES:  # engines interleaved, so drifts fall on both alike
            r = run_bench(segments=segments, engine=engine, repeats=args.repeats, workers=2,
                          population=args.population)
            rows.append({"engine": engine, "segments": segments,
                         "ms_per_eval_1": r["ms_per_eval_1"], "floor_ms": r["floor_ms"],
                         "overhead_ratio": r["overhead_ratio"],
                         "breakdown_ms": r["breakdown_ms"]})
            print(f"{engine} {segments} segments: {r['ms_per_eval_1']:.2f} ms "
                  f"(floor {r['floor_ms']:.2f}, ratio {r['overhead_ratio']:.3f})", flush=True)
    Path(args.out).write_text(json.dumps(rows, indent=2) + "\n")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=120)
    for engine, colour in zip(ENGINES, ("tab:orange", "tab:blue")):
        mine = [r for r in rows if r["engine"] == engine]
        xs = [r["segments"] for r in mine]
        ax.plot(xs, [r["ms_per_eval_1"] for r in mine], "o-", color=colour,
                label=f"{engine}: an evaluation")
        ax.plot(xs, [r["floor_ms"] for r in mine], "o--", color=colour, alpha=0.6,
                label=f"{engine}: its floor (bare steps)")
    ax.set_xlabel("segments")
    ax.set_ylabel("ms per 20 s evaluation, one worker")
    ax.set_xticks(SEGMENTS)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(frameon=False, fontsize=8)
    fig.tight_layout()
    fig.savefig(args.plot)


if __name__ == "__main__":
    main()
