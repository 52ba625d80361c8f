"""Issue 25's damage cases: 4 segments, `original` on Box2D, each kind of damage at a front
and a back joint (joint 8 is the head's right joint, joint 1 the tail's left; segment 4 the
head's, segment 1 the tail's), on each of the three seeds:

- the GA champion (Table 3's run on that seed) on the damaged body;
- adapt: map-guided trial and error in the map-elites run's repertoire on the same seed
  (at most 20 trials; adapt's defaults, alpha 1 and a length scale of 0.4 cells, which
  the pilots chose on other seeds' maps: docs/notebook.md), and the baseline, every elite
  tried;
- re-evolving from scratch on the damaged body (the GA, the champion's settings and seed;
  seed 1 only, to bound the cost): the evaluations it takes to reach what adapt found.

Writes docs/results/qd/damage.csv and damage.md (and the map-elites table, qd.md).
Resumable: each finished row is kept in damage.jsonl and not redone.
Run by docs/results/run-qd.sh after the map-elites runs; WORKERS (default 2) sets the
worker processes (the results are the same for any), QD_OUT the directory of the maps and
the tables (default docs/results/qd), QD_MAPS the maps' directory in it (default
map-elites; its tables are named after it when another: damage-map-elites-4x.md, ...), and
QD_REEVOLVE=0 skips re-evolving.
"""

from __future__ import annotations

import csv
import io
import json
import os
import statistics
import sys
from pathlib import Path

from rowlog import RowLog

import creepture_lab as cl
from creepture_lab.workflows.adapt import recover

ROOT = Path(__file__).resolve().parents[2]
OUT = Path(os.environ.get("QD_OUT", ROOT / "docs" / "results" / "qd")).resolve()
GA = ROOT / "docs" / "results" / "box2d-original" / "segments-4"
CASES = ("dead:8", "dead:1", "stuck:8", "stuck:1", "lost:4", "lost:1")
TIMES = (20.0, 60.0)
MAPS = os.environ.get("QD_MAPS", "map-elites")
TAG = "" if MAPS == "map-elites" else f"-{MAPS}"  # the tables' names: damage{TAG}.md, ...
REEVOLVE_SEEDS = (1,) if os.environ.get("QD_REEVOLVE", "1") != "0" else ()


def distances(genome: cl.Genome, config: cl.LabConfig) -> dict[str, float]:
    d = cl.simulate([genome], config, times=TIMES)[0].distances
    return {f"d{t:g}": d[t] for t in TIMES}


def reevolve(config: cl.LabConfig, target: float, out: Path,
             evaluator: cl.Evaluator) -> tuple[int | None, float]:
    """Evaluations the GA needs from scratch to reach ``target`` (None: not within its
    generations), and the best fitness it reached."""
    if (out / "checkpoint.npz").exists():
        run = cl.Evolution.resume(out, evaluator)
    elif (out / "history.csv").exists():  # finished earlier
        rows = cl.read_history(out / "history.csv")
        hit = next((r for r in rows if r.best_fitness >= target), None)
        return (hit.evaluations if hit else None), max(r.best_fitness for r in rows)
    else:
        run = cl.Evolution(config, evaluator, out)
    with run:
        while not run.finished:
            stats = run.step()
            if stats.best_fitness >= target:
                return stats.evaluations, stats.best_fitness
    rows = cl.read_history(out / "history.csv")
    return None, max(r.best_fitness for r in rows)


def one_row(r: int, damage: str, evaluator: cl.Evaluator) -> dict[str, object]:
    champion = cl.load_genome(GA / f"run-{r}" / "best.yaml")
    rep = cl.Repertoire.load(OUT / MAPS / f"run-{r}")
    hurt = champion.config.with_value("body.damage", damage)
    ga_hurt = cl.simulate([champion.genome], hurt, times=TIMES)[0]
    found = recover(rep, damage, evaluator)
    every = recover(rep, damage, evaluator, every_elite=True)
    best_cell = tuple(int(v) for v in rep.cells[found.search.best.cell])
    row: dict[str, object] = {
        "seed_run": r, "damage": damage,
        "ga_whole_d20": distances(champion.genome, champion.config)["d20"],
        "ga_fitness": ga_hurt.fitness, **{f"ga_{k}": v for k, v in
                                          distances(champion.genome, hurt).items()},
        "adapt_trials": found.search.count, "adapt_cell": f"{best_cell[0]},{best_cell[1]}",
        "adapt_fitness": found.best.fitness,
        **{f"adapt_{k}": v for k, v in
           distances(rep.genome(best_cell), found.config).items()},
        "every_elite_trials": every.search.count, "every_elite_fitness": every.best.fitness,
        "reevolve_evaluations": None, "reevolve_best": None,
    }
    if r in REEVOLVE_SEEDS:
        evals, best = reevolve(hurt, found.best.fitness,
                               OUT / "reevolve" / f"run-{r}-{damage.replace(':', '-')}",
                               evaluator)
        row["reevolve_evaluations"], row["reevolve_best"] = evals, best
    return row


def map_table(evaluator: cl.Evaluator) -> str:
    """Map-elites against the GA at the same evaluations, per seed."""
    lines = ["| run | evaluations | GA best fitness | map-elites best fitness | change | "
             "coverage | QD score | GA d20 / d60 | map-elites d20 / d60 |",
             "|---:|---:|---:|---:|---:|---:|---:|---|---|"]
    within, covered, equal = 0, [], True
    for r in (1, 2, 3):
        ga = cl.read_history(GA / f"run-{r}" / "history.csv")[-1]
        me = cl.read_history(OUT / MAPS / f"run-{r}" / "history.csv")[-1]
        gd = json.loads((GA / f"run-{r}" / "replay.json").read_text())["distance"]
        md = json.loads((OUT / MAPS / f"run-{r}" / "replay.json").read_text())
        md = md["distance"]
        lines.append(f"| {r} | {ga.evaluations} / {me.evaluations} | {ga.best_fitness:.1f} | "
                     f"{me.best_fitness:.1f} | {100 * (me.best_fitness / ga.best_fitness - 1):+.0f} % | "
                     f"{100 * me.coverage:.0f} % | {me.qd_score:.0f} | "
                     f"{gd['20']:.1f} / {gd['60']:.1f} | {md['20']:.1f} / {md['60']:.1f} |")
        within += me.best_fitness >= 0.9 * ga.best_fitness
        covered.append(me.coverage)
        equal &= ga.evaluations == me.evaluations
    lines += ["", ("" if equal else "Not at equal evaluations (see the column): ") +
              f"map-elites' champion is within 10 % of the GA's (or above it) in {within} of 3 "
              f"runs; the map is {100 * min(covered):.0f} to {100 * max(covered):.0f} % "
              "filled (the goal: within 10 % on at least 30 %)."]
    return "\n".join(lines) + "\n"


def main() -> int:
    OUT.mkdir(parents=True, exist_ok=True)
    log = RowLog(OUT / f"damage{TAG}.jsonl")
    with cl.make_evaluator(int(os.environ.get("WORKERS", "2"))) as evaluator:
        (OUT / f"qd{TAG}.md").write_text(map_table(evaluator))
        for r in (1, 2, 3):
            for damage in CASES:
                if not log.has(seed_run=r, damage=damage):
                    log.add(one_row(r, damage, evaluator))
    write_tables(log.rows)
    return 0


def write_tables(rows: list[dict[str, object]]) -> None:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
    (OUT / f"damage{TAG}.csv").write_text(buf.getvalue())
    again_column = bool(REEVOLVE_SEEDS)
    lines = ["| damage | GA champion on the damaged body: d20 (each run) | adapt: trials | "
             "adapt: d20 | every elite: best fitness vs adapt's |" +
             (" re-evolved (run 1): evaluations to reach adapt's fitness |" if again_column
              else ""), "|---|---|---|---|---|" + ("---|" if again_column else "")]
    for damage in CASES:
        rs = [r for r in rows if r["damage"] == damage]
        re_ = [r for r in rs if r["reevolve_best"] is not None]
        ga_d20 = ", ".join(f"{r['ga_d20']:.1f}" for r in rs)
        trials = ", ".join(str(r["adapt_trials"]) for r in rs)
        adapt_d20 = ", ".join(f"{r['adapt_d20']:.1f}" for r in rs)
        every = ", ".join(f"{r['every_elite_fitness']:.1f} vs {r['adapt_fitness']:.1f}"
                          for r in rs)
        again = ", ".join(str(r["reevolve_evaluations"] or "> 10530") for r in re_)
        lines.append(f"| {damage} | {ga_d20} | {trials} | {adapt_d20} | {every} |" +
                     (f" {again} |" if again_column else ""))
    beats = sum(1 for d in CASES if statistics.mean(
        float(r["adapt_d20"]) for r in rows if r["damage"] == d) > statistics.mean(
        float(r["ga_d20"]) for r in rows if r["damage"] == d))
    recovered = statistics.mean(float(r["adapt_d20"]) / float(r["ga_whole_d20"]) for r in rows)
    matched = sum(float(r["adapt_fitness"]) >= float(r["every_elite_fitness"]) for r in rows)
    trials = statistics.mean(int(r["adapt_trials"]) for r in rows)  # type: ignore[call-overload]
    lines += ["", f"adapt's gait goes further than the GA champion on the damaged body (mean "
              f"over the runs, 20 s) in {beats} of {len(CASES)} cases; it recovers on average "
              f"{100 * recovered:.0f} % of the undamaged champion's 20 s distance (the goals: "
              f"5 of 6 and 60 %). It found the best of every elite in {matched} of "
              f"{len(rows)} rows, in {trials:.1f} trials on average."]
    (OUT / f"damage{TAG}.md").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    sys.exit(main())
