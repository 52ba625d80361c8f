"""Evolve a Creepture into a run directory and plot its fitness curve with matplotlib.

    python examples/evolve_and_plot.py [--out runs/example] [--full]

By default a small run (2 segments, population 30, 15 generations: seconds); --full runs the
paper's size (4 segments, population 100, 150 generations: minutes).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import creepture_lab as cl


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="runs/example-evolve")
    parser.add_argument("--full", action="store_true", help="the paper's size")
    args = parser.parse_args()

    config = cl.load_config("paper")
    if not args.full:
        config = config.with_overrides({"body.segments": 2, "ga.population": 30,
                                        "ga.elites": 8, "ga.generations": 15})

    def report(stats: cl.GenerationStats) -> None:
        print(f"generation {stats.generation}: best {stats.best_fitness:.2f}, "
              f"distance {stats.best_distance:.2f}, diversity {stats.weight_diversity:.3f}")

    with cl.make_evaluator(workers=2) as evaluator, \
            cl.Evolution(config, evaluator, args.out) as run:
        run.run(on_generation=report)
        best = run.best
    assert best is not None

    history = cl.read_history(Path(args.out) / "history.csv")
    x = [h.generation for h in history]
    fig, ax = plt.subplots(figsize=(6, 3.5), dpi=110)
    ax.plot(x, [h.best_fitness for h in history], label="best")
    ax.plot(x, [h.mean_fitness for h in history], label="mean")
    ax.set_xlabel("generation")
    ax.set_ylabel("fitness (eq. 6)")
    ax.legend()
    fig.tight_layout()
    png = Path(args.out) / "fitness.png"
    fig.savefig(png)

    random = cl.simulate([cl.Genome.random(config.body.segments, np.random.default_rng(0))],
                         config)[0]
    print(f"best fitness {best.fitness:.2f} (a random genome: {random.fitness:.2f}); "
          f"plot in {png}")


if __name__ == "__main__":
    main()
