"""Evolve on a Dask cluster: here a LocalCluster on this machine, the same code as for a
SLURM or Kubernetes cluster (pass its scheduler address instead of "local").

    python examples/dask_local.py [--scheduler local|tcp://HOST:PORT] [--full]

The results are bit-identical to the same run in a local process pool; the script checks.
Needs the [cluster] extra.
"""

from __future__ import annotations

import argparse
import tempfile

import creepture_lab as cl


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scheduler", default="local")
    parser.add_argument("--full", action="store_true")
    args = parser.parse_args()

    config = cl.load_config("paper")
    if not args.full:
        config = config.with_overrides({"body.segments": 2, "ga.population": 24,
                                        "ga.elites": 6, "ga.generations": 5})
    histories = {}
    for name, evaluator in (("dask", lambda: cl.make_evaluator(2, args.scheduler)),
                            ("processes", lambda: cl.make_evaluator(2))):
        with tempfile.TemporaryDirectory() as out, evaluator() as ev, \
                cl.Evolution(config, ev, out) as run:
            print(f"{name}: {ev.describe()}")
            run.run()
            histories[name] = [(h.best_fitness, h.mean_fitness) for h in run.history]
    assert histories["dask"] == histories["processes"], "Dask and the pool disagree"
    best = histories["dask"][-1][0]
    print(f"best fitness {best:.3f} after {len(histories['dask'])} generations, "
          "bit-identical on Dask and in the process pool")


if __name__ == "__main__":
    main()
