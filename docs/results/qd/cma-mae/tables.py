"""Issue 34: map-elites' emitters side by side, from their run directories.

    python3 docs/results/qd/cma-mae/tables.py pilot   # pilot/<variant>/seed-S -> pilot.md
    python3 docs/results/qd/cma-mae/tables.py full    # full/<variant>/seed-S -> full.md, .csv

Per run: the best elite, the coverage and the QD score after 1,000 evaluations (the
generation whose count first reaches it) and at the end, the number of CMA-ES restarts is
not recorded. The full table adds the anchors: the paper GA's champion on the same seed
(docs/results/search/runs/segments-4/ga) and the QD score ratio against the crossover
emitter on that seed."""

from __future__ import annotations

import csv
import sys
from pathlib import Path

import numpy as np

from creepture_lab.runs.run import read_history

HERE = Path(__file__).parent
GA = HERE.parents[1] / "search" / "runs" / "segments-4" / "ga"
MARKS = (1000, 3530, 10530)


def row_at(history: list, evaluations: int) -> object | None:
    """The first generation whose evaluation count reaches ``evaluations``."""
    return next((r for r in history if r.evaluations >= evaluations), None)


def runs(part: str) -> list[dict[str, object]]:
    out = []
    for run in sorted((HERE / part).glob("*/seed-*")):
        history = read_history(run / "history.csv")
        if not history:
            continue
        row: dict[str, object] = {"variant": run.parent.name,
                                  "seed": int(run.name.split("-")[1]),
                                  "evaluations": history[-1].evaluations}
        for mark in MARKS:
            at = row_at(history, mark)
            best = max(r.best_fitness for r in history if r.evaluations <= at.evaluations) \
                if at else float("nan")
            row |= {f"best@{mark}": best,
                    f"coverage@{mark}": at.coverage if at else float("nan"),
                    f"qd@{mark}": at.qd_score if at else float("nan")}
        ga = GA / run.name / "history.csv"
        if part == "full" and ga.exists():
            row["ga_best"] = max(r.best_fitness for r in read_history(ga))
        out.append(row)
    return out


def median(rows: list[dict[str, object]], key: str) -> float:
    values = [float(r[key]) for r in rows if key in r]  # type: ignore[arg-type]
    return float(np.median(values)) if values else float("nan")


def table(rows: list[dict[str, object]], mark: int) -> str:
    lines = [f"| emitter | seed | best elite @{mark:,} | coverage | QD score |",
             "|---|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r['variant']} | {r['seed']} | {r[f'best@{mark}']:.1f} | "
                     f"{float(r[f'coverage@{mark}']):.0%} | {r[f'qd@{mark}']:.0f} |")
    variants = sorted({str(r["variant"]) for r in rows})
    lines += ["", f"| emitter | median best @{mark:,} | median coverage | median QD score |",
              "|---|---:|---:|---:|"]
    for v in variants:
        mine = [r for r in rows if r["variant"] == v]
        lines.append(f"| {v} | {median(mine, f'best@{mark}'):.1f} | "
                     f"{median(mine, f'coverage@{mark}'):.0%} | "
                     f"{median(mine, f'qd@{mark}'):.0f} |")
    return "\n".join(lines)


def ceiling() -> tuple[int, float, int]:
    """Every 4-segment map on this grid the project holds (section 6's, the 4 x budget maps,
    the pilots, these runs): the cells any of them filled, the QD score of a map holding the
    fittest elite each of those cells ever had (offset -100), and the maps read."""
    best: dict[int, float] = {}
    maps = 0
    for path in sorted(HERE.parent.rglob("archive.npz")):
        with np.load(path) as archive:
            meta = str(archive["meta"])
            if '"dims": [10, 10]' not in meta or "segments: 4" not in meta:
                continue
            maps += 1
            for index, fitness in zip(archive["index"].tolist(), archive["fitness"].tolist()):
                best[index] = max(best.get(index, -np.inf), fitness)
    return len(best), sum(f + 100.0 for f in best.values()), maps


def main(part: str) -> None:
    rows = runs(part)
    mark = 3530 if part == "pilot" else 10530
    text = [f"# Map-elites emitters: {part} runs", "",
            "Made by `python3 docs/results/qd/cma-mae/tables.py " + part + "`.", "",
            table(rows, 1000), "", table(rows, mark), ""]
    whole = [r for r in rows if int(r["evaluations"]) >= 10530]  # type: ignore[call-overload]
    if part == "pilot" and whole:  # the pilot runs continued to the full budget
        text += ["The pilot runs continued to the full budget (pilot-longer.sh, "
                 "pilot-one.sh, pilot-fitness.sh; -fN: N of the 5 instances rank by "
                 "fitness):", "", table(whole, 10530), ""]
    if part == "full":
        mae = sorted({str(r["variant"]) for r in rows} - {"crossover"})
        text += ["| seed | GA champion | crossover best | "
                 + " | ".join(f"{v} best | QD ratio {v} / crossover" for v in mae) + " |",
                 "|---:|---:|---:|" + "---:|---:|" * len(mae)]
        for seed in sorted({int(r["seed"]) for r in rows}):  # type: ignore[call-overload]
            by = {r["variant"]: r for r in rows if r["seed"] == seed}
            if "crossover" not in by or not set(mae) & set(by):
                continue
            c = by["crossover"]
            ga = next(float(r.get("ga_best", float("nan"))) for r in by.values())
            cells_ = [f"{by[v][f'best@{mark}']:.1f} | "
                      f"{float(by[v][f'qd@{mark}']) / float(c[f'qd@{mark}']):.2f}"
                      if v in by else " | " for v in mae]
            text.append(f"| {seed} | {ga:.1f} | {c[f'best@{mark}']:.1f} | "
                        + " | ".join(cells_) + " |")
        cells, score, maps = ceiling()
        text += ["", f"The ceiling: the {maps} 4-segment maps on this grid filled {cells} cells "
                 f"between them; a map holding each cell's fittest elite ever found would "
                 f"score {score:.0f}.", ""]
        with open(HERE / "full.csv", "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(rows[0]))
            writer.writeheader()
            writer.writerows(rows)
    (HERE / f"{part}.md").write_text("\n".join(text) + "\n")
    print("\n".join(text))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "pilot")
