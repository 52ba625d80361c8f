"""Pilot (issue 34): pycma's integer handling against cmaes' CMA-ES with Margin for the
ternary weights, on paired pilot seeds left out of the full runs.

    .venv/bin/python docs/results/search/pilot_cma_libraries.py > docs/results/search/pilot-libraries.csv

Box2D, the ``original`` preset, 4 segments, portable numerics; 2,100 evaluations a run (the
goal's horizon); both libraries start at the same random genome with step 0.3 and their
default population (4 + 3 ln n). The weights are relaxed to [-1, 1] and rounded."""

from __future__ import annotations

import math
import sys

import numpy as np

from creepture_lab.model.config import load_config
from creepture_lab.model.genome import Genome
from creepture_lab.runs.evaluation import make_evaluator
from creepture_lab.runs.pinning import restart_pinned_for

SEGMENTS, BUDGET, SIGMA, SEEDS = 4, 2100, 0.3, (9001, 9002, 9003)


def genomes_of(xs: np.ndarray, num: int) -> list[Genome]:
    nw = num * num
    return [Genome(np.clip(np.rint(x[:nw]), -1, 1).astype(np.int8).reshape(num, num),
                   np.clip(np.rint(np.clip(x[nw:], -1, 1) * 1000) / 1000, -1, 1)
                   .reshape(num, 4)) for x in xs]


def run(library: str, seed: int, evaluator, config) -> list[tuple[int, float]]:
    num = config.num
    n = num * num + 4 * num
    x0 = np.random.default_rng(seed).uniform(-1, 1, n)
    lam = 4 + int(3 * math.log(n))
    curve, best, used = [], -math.inf, 0
    if library == "pycma":
        import cma

        es = cma.CMAEvolutionStrategy(x0, SIGMA, {
            "popsize": lam, "seed": seed, "bounds": [-1, 1], "verbose": -9,
            "integer_variables": list(range(num * num))})
    else:
        from cmaes import CMAwM

        steps = np.r_[np.ones(num * num), np.zeros(4 * num)]
        es = CMAwM(mean=x0, sigma=SIGMA, bounds=np.tile([-1.0, 1.0], (n, 1)), steps=steps,
                   population_size=lam, seed=seed)
    while used < BUDGET:
        if library == "pycma":
            xs = np.array(es.ask())
            evals = xs
        else:
            pairs = [es.ask() for _ in range(lam)]
            evals = np.array([p[0] for p in pairs])
            xs = np.array([p[1] for p in pairs])
        results = evaluator.evaluate(genomes_of(evals, num), config)
        fit = np.array([r.fitness for r in results])
        fit = np.where(np.isfinite(fit), fit, -1e6)
        if library == "pycma":
            es.tell(list(xs), list(-fit))
        else:
            es.tell(list(zip(xs, -fit)))
        used += lam
        best = max(best, float(fit.max()))
        curve.append((used, best))
    return curve


def main() -> None:
    restart_pinned_for("portable")
    config = load_config("original").with_overrides(
        {"body.segments": SEGMENTS, "body.engine": "box2d"})
    print("library,seed,evaluations,best")
    with make_evaluator(2) as evaluator:
        for seed in SEEDS:
            for library in ("pycma", "cmaes-margin"):
                for used, best in run(library, seed, evaluator, config):
                    if used % 100 < 17 or used >= BUDGET:
                        print(f"{library},{seed},{used},{best:.6f}")
                sys.stdout.flush()


if __name__ == "__main__":
    main()
