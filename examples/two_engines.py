"""Replay one genome in both physics engines and plot the head's path in each.

    python examples/two_engines.py [GENOME.yaml] [--seconds 20] [--out head-paths.png]

Without a genome file it uses a gait evolved with the original program's settings
(tests/data/gait-2-segments.yaml). The two engines agree for the first seconds and then part:
the model is chaotic. Needs the [box2d] extra.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import creepture_lab as cl

GAIT = Path(__file__).resolve().parents[1] / "tests" / "data" / "gait-2-segments.yaml"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("genome", nargs="?", default=str(GAIT))
    parser.add_argument("--seconds", type=float, default=20.0)
    parser.add_argument("--out", default="runs/head-paths.png")
    args = parser.parse_args()

    saved = cl.load_genome(args.genome)
    fig, ax = plt.subplots(figsize=(7, 3), dpi=110)
    for engine in cl.ENGINES:
        config = saved.config.with_value("body.engine", engine)
        cl.check_engine(config.body)  # one clear line if Box2D is not installed
        result = cl.simulate([saved.genome], config, times=(args.seconds,), record=True)[0]
        assert result.frames is not None
        head = cl.Layout.of(config.body).head
        path = result.frames[:, head, :2]
        ax.plot(path[:, 0], path[:, 1], label=f"{engine}: {result.distances[args.seconds]:.1f}")
        print(f"{engine}: distance {result.distances[args.seconds]:.2f} at {args.seconds:g} s, "
              f"fitness {result.fitness:.2f}")
    ax.set_xlabel("x")
    ax.set_ylabel("head height y")
    ax.legend(title="engine: distance")
    fig.tight_layout()
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out)
    print(f"plot in {args.out}")


if __name__ == "__main__":
    main()
