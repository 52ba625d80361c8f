"""Issue 34's tables and figures from the committed runs (run-search.sh, transfer.sh).

    .venv/bin/python docs/results/search/summarise.py

Writes docs/results/search/summary.md, searches.csv and curves-segments-N.png."""

from __future__ import annotations

import csv
import json
import statistics
from pathlib import Path

import numpy as np

from creepture_lab import plot_groups, read_groups, table_of_groups

HERE = Path(__file__).parent
RUNS = HERE / "runs"
MARKS = (1000, 2100, 10530)
ORDER = ("ga", "random", "cma-es", "cma-es-best", "ga-wave", "cma-es-wave", "ga-wave-alternate",
         "ga-hybrid", "ga-hybrid-best", "cma-es-hybrid", "cma-es-hybrid-sigma-0.1")
PAPER_60S = {2: 185.0, 3: 138.0, 4: 119.0, 5: 61.0}  # Table 3, 60 s
# "faster to a good gait": the paper GA's median 150-generation champion at 4 segments
# (Table 3 under portable numerics, results.md section 7), to reach within 2,100 evaluations
ANCHOR = {4: 59.1}
# the fitnesses whose first reaching is counted (the last: the extrapolation's target)
TARGETS = {4: (30.0, 40.0, 50.0, ANCHOR[4]), 6: (10.0, 20.0, 30.0), 8: (10.0, 20.0, 25.0)}


def distance_60(run: Path) -> float | None:
    path = run / "replay.json"
    return json.loads(path.read_text())["distance"]["60"] if path.exists() else None


def finished(run: Path) -> bool:
    return (run / "replay.json").exists()


def main() -> None:
    lines, rows = ["# Searches at the GA's budget (issue 34)", ""], []
    for seg_dir in sorted(RUNS.glob("segments-*"), key=lambda p: int(p.name.split("-")[1])):
        segments = int(seg_dir.name.split("-")[1])
        searches = [seg_dir / s for s in ORDER if (seg_dir / s).is_dir()]
        specs = []
        for s in searches:
            done = [r for r in sorted(s.glob("seed-*")) if finished(r)]
            if done:
                specs.append(f"{s.name}=" + ",".join(map(str, done)))
        if not specs:
            continue
        groups = read_groups(specs)
        lines += [f"## {segments} segments", "",
                  "Best fitness found within N evaluations, median [interquartile range]:",
                  "", table_of_groups(groups, MARKS)]
        lines += ["| search | 60 s distance of each run's best (median, runs) |", "|---|---|"]
        for g in groups:
            d = [distance_60(c.path) for c in g.curves]
            d = [x for x in d if x is not None]
            lines.append(f"| {g.name} | {statistics.median(d):.1f} ({', '.join(f'{x:.1f}' for x in d)}) |")
            for c in g.curves:
                rows.append({"segments": segments, "search": g.name, "run": c.path.name,
                             **{f"best_at_{m}": float(c.at(np.array([m]))[0]) for m in MARKS},
                             "evaluations": int(c.evaluations[-1]),
                             "best": float(c.best[-1]), "distance_60": distance_60(c.path)})
        lines += against_random(groups)
        lines += against(groups, "ga", "the paper's GA", only=("ga-wave-alternate", "ga-hybrid",
                                                                "ga-hybrid-best"))
        lines += against(groups, "cma-es", "direct CMA-ES",
                         only=("cma-es-hybrid", "cma-es-hybrid-sigma-0.1"))
        if segments in TARGETS:
            lines += to_reach(groups, TARGETS[segments], extrapolate=segments in ANCHOR)
        if segments in PAPER_60S:
            lines.append(f"\nTable 3 at {segments} segments, 60 s: {PAPER_60S[segments]:g}.")
        lines.append("")
        plot_groups(groups, HERE / f"curves-segments-{segments}.png",
                    f"{segments} segments, Box2D, original (portable numerics)")
    lines += transfer()
    lines += transfer_states()
    (HERE / "summary.md").write_text("\n".join(lines) + "\n")
    with open(HERE / "searches.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    print((HERE / "summary.md").read_text())


def against_random(groups: list) -> list[str]:
    """The issue's honesty check: each search against random sampling on the same seed."""
    return against(groups, "random", "random sampling")


def against(groups: list, baseline: str, title: str,
            only: tuple[str, ...] | None = None) -> list[str]:
    """Each search (of ``only``, if given) against ``baseline`` on the same seed."""
    by_name = {g.name: {c.path.name: c for c in g.curves} for g in groups}
    base = by_name.get(baseline)
    if not base:
        return []
    lines = ["", f"Against {title} on the same seed (seeds won, median gain):", "",
             "| search | at 1,000 evals | at 10,530 evals |", "|---|---|---|"]
    for name, runs in by_name.items():
        if name == baseline or (only is not None and name not in only):
            continue
        cells = []
        for mark in (1000, 10530):
            pairs = [(float(c.at(np.array([mark]))[0]), float(base[seed].at(np.array([mark]))[0]))
                     for seed, c in runs.items() if seed in base]
            pairs = [(a, b) for a, b in pairs if not (np.isnan(a) or np.isnan(b))]
            if not pairs:
                cells.append("–")
                continue
            won = sum(a > b for a, b in pairs)
            gain = statistics.median((a - b) / abs(b) for a, b in pairs)
            cells.append(f"{won} of {len(pairs)}, {100 * gain:+.0f} %")
        lines.append(f"| {name} | {cells[0]} | {cells[1]} |")
    return lines


def first_reach(curve, target: float) -> float:
    """The evaluations after which a run's best first reaches target (inf: never)."""
    hit = np.flatnonzero(curve.best >= target)
    return float(curve.evaluations[hit[0]]) if hit.size else float("inf")


def to_reach(groups: list, targets: tuple[float, ...], extrapolate: bool) -> list[str]:
    """How far each search is from the "faster" goal: the median evaluations to reach each
    fitness (a run that never does counts as beyond every other); with ``extrapolate``, the
    rate the median best gains per doubling of the evaluations from 2,100 to 10,530, and
    where that rate reaches the anchor (the last target)."""
    head = " | ".join(f"fitness {t:g}" for t in targets)
    more = f" | gain per doubling | extrapolated to {targets[-1]:g}" if extrapolate else ""
    lines = ["", "Evaluations to first reach a fitness, median over the runs (in brackets, the "
             "runs that reach it)" + ("; and the median best's gain per doubling from 2,100 "
             f"to 10,530 evaluations, extrapolated to {targets[-1]:g}" if extrapolate else "") +
             ":", "", f"| search | {head}{more} |",
             "|---|" + "---:|" * (len(targets) + 2 * extrapolate)]
    for g in groups:
        cells = []
        for t in targets:
            hits = [first_reach(c, t) for c in g.curves]
            median = statistics.median(hits)
            reached = sum(np.isfinite(hits))
            shown = "> 10,530" if np.isinf(median) else f"{median:,.0f}"
            cells.append(f"{shown} ({reached} of {len(hits)})")
        if extrapolate:
            low, high = g.quantiles(np.array([2100, 10530]))[1]
            gain = (high - low) / np.log2(10530 / 2100)
            beyond = 10530 * 2 ** ((targets[-1] - high) / gain) if gain > 0 else float("inf")
            cells += [f"{gain:.1f}", "> 1,000,000" if beyond > 1e6 else f"{beyond:,.0f}"]
        lines.append(f"| {g.name} | " + " | ".join(cells) + " |")
    return lines


def transfer() -> list[str]:
    out = HERE / "transfer"
    if not out.exists():
        return []
    lines = ["## A 2-segment genome on longer bodies", "",
             "| 2-segment run | on 4: 60 s | on 6 | on 8 | fine-tuned on 8 (1,008 evals): fitness, 60 s |",
             "|---|---|---|---|---|"]
    for first in sorted(out.glob("*-on-4.json")):
        stem = first.name[:-len("-on-4.json")]
        d = [json.loads((out / f"{stem}-on-{s}.json").read_text())["distance"]["60"]
             for s in (4, 6, 8)]
        tuned = out / "finetune-8" / stem
        cell = "–"
        if (tuned / "replay.json").exists():
            r = json.loads((tuned / "replay.json").read_text())
            cell = f"{r['fitness']:.1f}, {r['distance']['60']:.1f}"
        lines.append(f"| {stem} | {d[0]:.1f} | {d[1]:.1f} | {d[2]:.1f} | {cell} |")
    return [*lines, ""]


def transfer_states() -> list[str]:
    """transfer-states.sh: the 2-segment bests grown by each state rule (median 60 s)."""
    out = HERE / "transfer" / "states"
    if not out.exists():
        return []
    lines = ["## 2-segment bests grown by each state rule (transfer-states.sh)", "",
             "60 s distance on 4, 6 and 8 segments with no further evaluation, median "
             "[min, max] over seeds 1-10:", "",
             "| 2-segment runs | rule | on 4 | on 6 | on 8 |", "|---|---|---|---|---|"]
    for source in ("ga", "cma-es"):
        for rule in ("linear", "alternate"):
            cells = []
            for segments in (4, 6, 8):
                d = [json.loads(f.read_text())["distance"]["60"]
                     for f in sorted(out.glob(f"{source}-seed-*-{rule}-on-{segments}.json"))]
                cells.append(f"{statistics.median(d):.1f} [{min(d):.1f}, {max(d):.1f}]"
                             if d else "–")
            lines.append(f"| {source} | {rule} | " + " | ".join(cells) + " |")
    lines += ["", "Fine-tuned directly on 8 segments for 1,008 evaluations from the grown "
              "genome (fitness, 60 s distance):", "",
              "| 2-segment run | grown linearly (transfer.sh) | grown alternately |",
              "|---|---|---|"]
    for source in ("ga", "cma-es"):
        for seed in (1, 2, 3):
            runs = (HERE / "transfer" / "finetune-8" / f"segments-2-{source}-seed-{seed}",
                    out / "finetune-8" / f"{source}-seed-{seed}-alternate")
            cells = []
            for run in runs:
                r = run / "replay.json"
                done = json.loads(r.read_text()) if r.exists() else None
                cells.append(f"{done['fitness']:.1f}, {done['distance']['60']:.1f}"
                             if done else "–")
            lines.append(f"| {source} seed {seed} | {cells[0]} | {cells[1]} |")
    return [*lines, ""]


if __name__ == "__main__":
    main()
