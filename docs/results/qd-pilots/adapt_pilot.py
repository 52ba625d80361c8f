"""Issue 25's adapt pilots (docs/notebook.md): map-guided trial and error's settings (the
stop fraction alpha, the kernel's length scale, the prior mean) on paired damage cases:
every setting on the same maps, seeds and cases. Each elite is evaluated once per damaged
body (cached in CACHE) and every setting's trials read those evaluations, so the settings
differ only in which cells they try.

Usage: adapt_pilot.py MAPS GA CACHE, MAPS and GA holding seed-N run directories (a
map-elites run's and the GA's on the same seed). Distances are over the fitness window."""

from __future__ import annotations

import itertools
import json
import statistics
import sys
from pathlib import Path

import numpy as np

import creepture_lab as cl
from creepture_lab.workflows.adapt import map_guided

CASES = ("dead:8", "dead:1", "stuck:8", "stuck:1", "lost:4", "lost:1")
ALPHAS = (0.9, 0.95, 1.0)
CELLS = (0.4, 0.8, 1.6, 3.2)     # the length scale in cells of the grid
PRIORS = ("map", "flat")     # the map's fitness, or its mean everywhere (no map)


def evaluations(maps: Path, ga: Path, cache: Path) -> dict[str, dict[str, object]]:
    done = json.loads(cache.read_text()) if cache.exists() else {}
    evaluator = cl.LocalEvaluator()
    for run in sorted(p for p in maps.iterdir() if (p / "done").exists()):
        rep = cl.Repertoire.load(run)
        champion = cl.load_genome(ga / run.name / "best.yaml")
        whole = cl.simulate([champion.genome], champion.config)[0].distance
        genomes = [rep.genome((int(i), int(j))) for i, j in rep.cells]
        for damage in CASES:
            key = f"{run.name} {damage}"
            if key in done:
                continue
            hurt = rep.config.with_value("body.damage", damage)
            evs = evaluator.evaluate(genomes, hurt)
            ga_hurt = cl.simulate([champion.genome],
                                  champion.config.with_value("body.damage", damage))[0]
            done[key] = {"fitness": [e.fitness if e.valid else None for e in evs],
                         "distance": [e.distance if e.valid else None for e in evs],
                         "ga_whole": whole, "ga_hurt": ga_hurt.distance,
                         "prior": rep.fitness.tolist(), "measures": rep.measures.tolist(),
                         "dims": list(rep.dims)}
            cache.write_text(json.dumps(done))
    return done


def one(case: dict[str, object], alpha: float, cells: float, prior: str) -> tuple[int, float]:
    fitness = case["fitness"]
    p = np.asarray(case["prior"], dtype=float)
    broken = float(p.min() - (p.max() - p.min()) - 1.0)   # as recover()
    values = [broken if f is None else float(f) for f in fitness]  # type: ignore[union-attr]
    mean = p if prior == "map" else np.full(len(p), p.mean())
    found = map_guided(np.asarray(case["measures"]), mean, lambda c: values[c], alpha=alpha,
                       length_scale=cells / float(np.mean(case["dims"])))  # type: ignore
    d = case["distance"][found.best.cell]  # type: ignore[index]
    return found.count, float("nan") if d is None else float(d)


def score(rows: dict[str, tuple[int, float]], data: dict[str, dict[str, object]]
          ) -> tuple[int, float, float]:
    """Cases (of 6) where the mean over seeds beats the GA champion's damaged distance; the
    mean fraction of the undamaged champion's distance; the mean trials."""
    beats = 0
    for damage in CASES:
        keys = [k for k in rows if k.endswith(" " + damage)]
        if statistics.mean(rows[k][1] for k in keys) > \
                statistics.mean(float(data[k]["ga_hurt"]) for k in keys):  # type: ignore
            beats += 1
    kept = statistics.mean(rows[k][1] / float(data[k]["ga_whole"]) for k in rows)  # type: ignore
    return beats, kept, statistics.mean(rows[k][0] for k in rows)


def main(maps: Path, ga: Path, cache: Path) -> None:
    data = evaluations(maps, ga, cache)
    print(f"{maps}: {len(data)} cases")
    print("| alpha | length scale (cells) | prior | beats the GA champion (of 6) | "
          "kept (mean) | trials (mean) |")
    print("|---|---|---|---|---|---|")
    for alpha, cells, prior in itertools.product(ALPHAS, CELLS, PRIORS):
        rows = {k: one(c, alpha, cells, prior) for k, c in data.items()}
        b, kept, t = score(rows, data)
        print(f"| {alpha:g} | {cells:g} | {prior} | {b} | {100 * kept:.0f} % | {t:.1f} |")
    every = {}
    for k, c in data.items():
        f = [-np.inf if v is None else v for v in c["fitness"]]  # type: ignore[union-attr]
        d = c["distance"][int(np.argmax(f))]  # type: ignore[index]
        every[k] = (len(f), float("nan") if d is None else float(d))
    b, kept, t = score(every, data)
    print(f"| every elite | | | {b} | {100 * kept:.0f} % | {t:.1f} |")


if __name__ == "__main__":
    main(Path(sys.argv[1]), Path(sys.argv[2]), Path(sys.argv[3]))
