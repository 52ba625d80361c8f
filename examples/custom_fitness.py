"""Your own fitness: centre-of-mass speed with a penalty on body height, evolved in worker
processes.

    python examples/custom_fitness.py [--out runs/example-fitness] [--full]

The measure is registered in this module, and the config names the module in
``fitness.plugin``: every worker process imports it before it evaluates, so the measure is
found wherever the evaluation runs (a process pool, or a Dask cluster whose workers can
import this file).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

import creepture_lab as cl

HEIGHT_PENALTY = 2.0


@cl.register_fitness("com_speed")
def com_speed(trial: cl.Trial) -> float:
    """Mean speed of the centre of mass along +x, less HEIGHT_PENALTY x its mean height
    above resting height (a gait that rears up to throw itself forward pays for it)."""
    com = trial.centre_of_mass()
    speed = (com[-1, 0] - com[0, 0]) / trial.seconds
    rise = np.maximum(com[:, 1] - com[0, 1], 0.0).mean()
    return float(speed - HEIGHT_PENALTY * rise)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="runs/example-fitness")
    parser.add_argument("--full", action="store_true")
    args = parser.parse_args()

    sys.path.insert(0, str(Path(__file__).resolve().parent))  # so workers find this module
    config = cl.load_config("paper").with_overrides(
        {"fitness.measure": "com_speed", "fitness.plugin": Path(__file__).stem})
    if not args.full:
        config = config.with_overrides({"body.segments": 2, "ga.population": 30,
                                        "ga.elites": 8, "ga.generations": 12})
    with cl.make_evaluator(workers=2) as evaluator, \
            cl.Evolution(config, evaluator, args.out) as run:
        run.run()
        best = run.best
    assert best is not None
    again = cl.simulate([best.genome], config)[0]  # the same measure, in this process
    random = cl.simulate([cl.Genome.random(config.body.segments, np.random.default_rng(0))],
                         config)[0]
    print(f"best com_speed {best.fitness:.3f} (replayed: {again.fitness:.3f}; a random "
          f"genome: {random.fitness:.3f}); run in {args.out}")


if __name__ == "__main__":
    main()
