"""Issue 25's ablation (docs/notebook.md): adapt with given settings on a directory of
map-elites runs (run-1..3) against Table 3's GA champions, the six damage cases, 20 s: how
many cases beat the damaged GA champion (mean over the runs) and the mean fraction of the
undamaged champion's 20 s distance kept. Usage: adapt_on_maps.py MAPS [ALPHA CELLS], or
adapt_on_maps.py MAPS every (the baseline: every elite tried)."""

from __future__ import annotations

import statistics
import sys
from pathlib import Path

import numpy as np

import creepture_lab as cl
from creepture_lab.workflows.adapt import ALPHA, CELLS_PER_LENGTH, recover

ROOT = Path(__file__).resolve().parents[3]
GA = ROOT / "docs" / "results" / "box2d-original" / "segments-4"
CASES = ("dead:8", "dead:1", "stuck:8", "stuck:1", "lost:4", "lost:1")


def d20(genome: cl.Genome, config: cl.LabConfig) -> float:
    return cl.simulate([genome], config, times=(20.0,))[0].distances[20.0]


def main(maps: Path, alpha: float, cells: float, every: bool = False) -> None:
    rows = []
    evaluator = cl.LocalEvaluator()
    for r in (1, 2, 3):
        champion = cl.load_genome(GA / f"run-{r}" / "best.yaml")
        rep = cl.Repertoire.load(maps / f"run-{r}")
        whole = d20(champion.genome, champion.config)
        for damage in CASES:
            found = recover(rep, damage, evaluator, alpha=alpha, every_elite=every,
                            length_scale=cells / float(np.mean(rep.dims)))
            cell = tuple(int(v) for v in rep.cells[found.search.best.cell])
            rows.append((damage, d20(champion.genome,
                                     champion.config.with_value("body.damage", damage)),
                         d20(rep.genome(cell), found.config), whole, found.search.count))
    beats = sum(statistics.mean(a for d, _, a, _, _ in rows if d == c) >
                statistics.mean(g for d, g, _, _, _ in rows if d == c) for c in CASES)
    kept = statistics.mean(a / w for _, _, a, w, _ in rows)
    trials = statistics.mean(t for *_, t in rows)
    how = "every elite" if every else f"alpha {alpha:g}, {cells:g} cells"
    print(f"{maps}: {how}: beats the damaged GA champion in {beats} "
          f"of 6, keeps {100 * kept:.0f} %, {trials:.1f} trials on average")


if __name__ == "__main__":
    args = sys.argv[1:]
    if args[1:] == ["every"]:
        main(Path(args[0]), ALPHA, CELLS_PER_LENGTH, every=True)
    else:
        main(Path(args[0]), float(args[1]) if len(args) > 1 else ALPHA,
             float(args[2]) if len(args) > 2 else CELLS_PER_LENGTH)
