"""What any repertoire of a map-elites run could hold for a damaged body: every genome the
run evaluated (10,530; the final seeds' 1x runs, rerun through the search's ask/tell and
checked against their committed best), evaluated again on each of issue 25's damaged
bodies; the best of them against the best of the final map (the every-elite baseline).

A map keeps one genome per cell of the whole body's gaits; this bounds what keeping more,
or other, genomes of the same search could give recovery.
Writes docs/results/qd/history-bound.jsonl (a row per run and case, resumable) and
history-bound.md. WORKERS (default 2). Run: python3 docs/results/qd_history_bound.py
"""

from __future__ import annotations

import os
import statistics
import sys
from pathlib import Path

import numpy as np
from qd_damage import CASES, GA  # the experiment's damage cases and champions
from rowlog import RowLog

import creepture_lab as cl
from creepture_lab.search.interface import make_search

ROOT = Path(__file__).resolve().parents[2]
QD = ROOT / "docs" / "results" / "qd"
OUT = QD / "history-bound.jsonl"


def search_history(run: Path, evaluator: cl.Evaluator) -> tuple[
        list[cl.Genome], list[cl.Evaluation], list[tuple[int, int]], cl.Repertoire]:
    """Every genome the run at ``run`` evaluated, in order, their results on the whole
    body, the map's cell each fell in, and its final map."""
    config = cl.load_config(run / "config.yaml")
    search = make_search(config)
    seen: list[cl.Genome] = []
    whole: list[cl.Evaluation] = []
    while search.generation < config.ga.generations:
        genomes = search.ask()
        results = evaluator.evaluate(genomes, search.evaluation_config)
        search.tell([r.fitness for r in results], results)
        seen += genomes
        whole += results
    stored = cl.read_history(run / "history.csv")[-1].best_fitness
    if search.best is None or search.best.fitness != stored:
        raise SystemExit(f"{run}: the rerun's best {search.best} is not the stored {stored}")
    rep = cl.Repertoire.load(run)
    measures = np.array([[e.descriptors[a] for a in rep.axes] for e in whole])
    grid = search.archive.int_to_grid_index(search.archive.index_of(measures))
    return seen, whole, [(int(i), int(j)) for i, j in grid], rep


def d20(genome: cl.Genome, config: cl.LabConfig) -> float:
    return cl.simulate([genome], config, times=(20.0,))[0].distances[20.0]


def main() -> int:
    log = RowLog(OUT)
    with cl.make_evaluator(int(os.environ.get("WORKERS", "2"))) as evaluator:
        for r in (1, 2, 3):
            if all(log.has(run=r, damage=c) for c in CASES):
                continue
            champion = cl.load_genome(GA / f"run-{r}" / "best.yaml")
            whole = d20(champion.genome, champion.config)
            history, whole_results, cells, rep = search_history(
                QD / "map-elites" / f"run-{r}", evaluator)
            elites = [cl.Genome(w, s) for w, s in zip(rep.weights, rep.states)]
            cell_fitness = rep.fitness_map()
            for damage in CASES:
                if log.has(run=r, damage=damage):
                    continue
                hurt = champion.config.with_value("body.damage", damage)
                fit = [e.fitness for e in evaluator.evaluate(history, hurt)]
                best = max(range(len(fit)), key=fit.__getitem__)
                efit = [e.fitness for e in evaluator.evaluate(elites, hurt)]
                ebest = max(range(len(efit)), key=efit.__getitem__)
                row = {"run": r, "damage": damage, "whole_d20": whole,
                       "genomes": len(history), "history_best_fitness": fit[best],
                       "history_best_d20": d20(history[best], hurt),
                       "history_best_index": best,
                       "history_best_whole_fitness": whole_results[best].fitness,
                       "history_best_cell": ",".join(map(str, cells[best])),
                       "its_cell_elite_fitness": float(cell_fitness[cells[best]]),
                       "elites": len(elites),
                       "elite_best_fitness": efit[ebest],
                       "elite_best_d20": d20(elites[ebest], hurt)}
                log.add(row)
    write_table(log.rows)
    return 0


def share(rows: list[dict], key: str) -> float:
    """The mean over ``rows`` of ``key`` as a fraction of the undamaged champion's d20."""
    return statistics.mean(x[key] / x["whole_d20"] for x in rows)


def write_table(rows: list[dict]) -> None:
    lines = ["| damage | best of the map's elites: d20 (runs 1-3) | share | best of all 10,530 "
             "genomes the run evaluated: d20 | share | that genome on the whole body: fitness "
             "vs its cell's elite |", "|---|---|---:|---|---:|---|"]
    for damage in CASES:
        rs = sorted((x for x in rows if x["damage"] == damage), key=lambda x: x["run"])
        elite = ", ".join(f"{x['elite_best_d20']:.1f}" for x in rs)
        every = ", ".join(f"{x['history_best_d20']:.1f}" for x in rs)
        kept = ", ".join(f"{x['history_best_whole_fitness']:.1f} vs "
                         f"{x['its_cell_elite_fitness']:.1f}" for x in rs)
        lines.append(f"| {damage} | {elite} | {100 * share(rs, 'elite_best_d20'):.0f} % | "
                     f"{every} | {100 * share(rs, 'history_best_d20'):.0f} % | {kept} |")
    beaten = sum(x["history_best_whole_fitness"] < x["its_cell_elite_fitness"] for x in rows)
    lines += ["", "The best of every genome a map-elites run evaluated keeps on average "
              f"{100 * share(rows, 'history_best_d20'):.0f} % of the undamaged champion's "
              "20 s distance on the damaged bodies; the best of its final map's elites "
              f"{100 * share(rows, 'elite_best_d20'):.0f} % (the goal for adapt: 60 %). "
              f"In {beaten} of {len(rows)} rows that genome's cell holds a genome fitter on "
              "the whole body, which the map keeps instead."]
    (QD / "history-bound.md").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    sys.exit(main())
