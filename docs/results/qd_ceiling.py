"""What a damaged body allows: the GA run from scratch on each of issue 25's damaged bodies
for the champion's whole budget (150 generations of 100, 10,530 evaluations; the champion's
settings and seed, for each of the three seeds), and the 20 s distance of its best.

This bounds what recovery can reach: adapt searches a map evolved on the whole body, in at
most 20 trials, so it can hardly go further than a whole GA run on the damaged body itself.
The goal it is measured against (60 % of the undamaged champion's 20 s distance, on
average) is set beside what these runs reach.

Writes docs/results/qd/ceiling/ (each run's config, best genome and history) and
ceiling.md there. Resumable: a finished run is read back, an interrupted one continues from
its checkpoint. WORKERS (default 1) sets the worker processes; the results are the same for
any. Run: python3 docs/results/qd_ceiling.py
"""

from __future__ import annotations

import json
import os
import statistics
import sys
from pathlib import Path

from qd_damage import CASES, GA  # the experiment's damage cases and champions
from rowlog import RowLog

import creepture_lab as cl

ROOT = Path(__file__).resolve().parents[2]
OUT = ROOT / "docs" / "results" / "qd" / "ceiling"
DAMAGE = ROOT / "docs" / "results" / "qd" / "damage.jsonl"


def evolve(config: cl.LabConfig, out: Path, evaluator: cl.Evaluator) -> None:
    """The GA's whole run on ``config`` in ``out`` (continued if interrupted)."""
    if (out / "history.csv").exists() and not (out / "checkpoint.npz").exists():
        return
    run = (cl.Evolution.resume(out, evaluator) if (out / "checkpoint.npz").exists()
           else cl.Evolution(config, evaluator, out))
    with run:
        while not run.finished:
            run.step()
    for bulk in ("checkpoint.npz", "generations.bin"):  # the history and best suffice
        (out / bulk).unlink(missing_ok=True)


def row(r: int, damage: str, evaluator: cl.Evaluator) -> dict[str, object]:
    champion = cl.load_genome(GA / f"run-{r}" / "best.yaml")
    hurt = champion.config.with_value("body.damage", damage)
    out = OUT / f"run-{r}-{damage.replace(':', '-')}"
    evolve(hurt, out, evaluator)
    best = cl.load_genome(out / "best.yaml")
    d20 = cl.simulate([best.genome], hurt, times=(20.0,))[0].distances[20.0]
    whole = json.loads((GA / f"run-{r}" / "replay.json").read_text())["distance"]["20"]
    last = cl.read_history(out / "history.csv")[-1]
    return {"seed_run": r, "damage": damage, "whole_d20": whole,
            "best_fitness": last.best_fitness, "evaluations": last.evaluations, "d20": d20}


def listed(rows: list[dict[str, object]], key: str) -> str:
    return ", ".join(f"{float(x[key]):.1f}" for x in rows)  # type: ignore[arg-type]


def table(rows: list[dict[str, object]]) -> str:
    adapt = {(d["seed_run"], d["damage"]): d for d in
             map(json.loads, DAMAGE.read_text().splitlines())}
    lines = ["| damage | undamaged champion d20 (runs 1-3) | GA from scratch on the damaged body, "
             "10,530 evaluations: d20 | its share of the champion's | adapt, at most 20 trials: "
             "d20 | adapt's share |", "|---|---|---|---:|---|---:|"]
    shares, adapt_shares = [], []
    for damage in CASES:
        rs = [x for x in rows if x["damage"] == damage]
        share = statistics.mean(float(x["d20"]) / float(x["whole_d20"]) for x in rs)
        a = [adapt[(x["seed_run"], damage)] for x in rs]
        a_share = statistics.mean(float(y["adapt_d20"]) / float(x["whole_d20"])
                                  for x, y in zip(rs, a, strict=True))
        shares.append(share)
        adapt_shares.append(a_share)
        lines.append(f"| {damage} | {listed(rs, 'whole_d20')} | {listed(rs, 'd20')} | "
                     f"{100 * share:.0f} % | {listed(a, 'adapt_d20')} | {100 * a_share:.0f} % |")
    lines += ["", f"A whole GA run on the damaged body keeps on average "
              f"{100 * statistics.mean(shares):.0f} % of the undamaged champion's 20 s distance "
              f"(adapt, in at most 20 trials of the undamaged body's map: "
              f"{100 * statistics.mean(adapt_shares):.0f} %; the goal: 60 %)."]
    return "\n".join(lines) + "\n"


def main() -> int:
    OUT.mkdir(parents=True, exist_ok=True)
    log = RowLog(OUT / "ceiling.jsonl")
    with cl.make_evaluator(int(os.environ.get("WORKERS", "1"))) as evaluator:
        for r in (1, 2, 3):
            for damage in CASES:
                if not log.has(seed_run=r, damage=damage):
                    log.add(row(r, damage, evaluator))
    (OUT / "ceiling.md").write_text(table(log.rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
