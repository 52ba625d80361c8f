"""The paper's experiment (section 2.4, Table 3): for each segment count, several independent
GA runs; each run's best replayed for 60 s, its distance taken at 20, 40 and 60 s; averaged.

Layout under the output directory:

    segments-S/run-R/     one run directory each (config, history, best, checkpoint)
    segments-S/run-R/replay.json   the best's distances at 20/40/60 s: written last, so its
                          presence means the run is finished and is never redone
    experiment.json       the seed and config every run was made with, and the segment
                          counts so far: a later command adds segment counts or runs, but
                          one with another seed or config is refused (its runs would not
                          belong in the same table)
    runs.csv              one row per finished run (seed, distances, fitness), all segments,
                          rewritten as each run finishes (so a stopped experiment has them)
    table3.csv, table3.md, table3.png   the means and spreads beside the paper's Table 3
"""

from __future__ import annotations

import csv
import io
import json
import statistics
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any, TextIO

import numpy as np

from ..errors import RunError
from ..model.config import LabConfig
from ..model.genome import SavedGenome
from ..model.simulation import simulate
from ..model.yamlio import write_atomic
from ..runs.evaluation import Evaluator
from ..runs.lifecycle import check_stop
from ..runs.progress import ProgressBar
from ..runs.run import Evolution

PAPER_TABLE3 = {2: (58, 122, 185), 3: (53, 110, 138), 4: (37, 71, 119), 5: (37, 58, 61)}
TIMES = (20.0, 40.0, 60.0)


def run_seed(base: int, segments: int, run: int) -> int:
    """An independent seed per (segments, run), derived from the experiment's seed."""
    return int(np.random.SeedSequence([base, segments, run]).generate_state(1, np.uint64)[0]
               >> np.uint64(1))


def replay_distances(best_yaml: str, times: Sequence[float] = TIMES) -> dict[str, Any]:
    """The fitness of a run's best genome, under its own config, and its distance at each of
    ``times`` (s): what ``creepture-lab replay --json`` prints for it."""
    saved = SavedGenome.from_yaml(best_yaml)
    times = sorted({*TIMES, *times})
    r = simulate([saved.genome], saved.config, times=times, check=check_stop)[0]
    return {"fitness": r.fitness, "valid": r.valid,
            "distance": {f"{t:g}": r.distances[t] for t in times}}


def run_experiment(config: LabConfig, segments: Sequence[int], runs: int, seed: int,
                   evaluator: Evaluator, out: str | Path, log: TextIO = sys.stderr,
                   times: Sequence[float] = ()) -> list[dict[str, Any]]:
    """Run (or resume) the experiment; ``times`` adds replay times to the 20, 40, 60 s."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    earlier = _earlier_segments(out, config, seed)
    write_atomic(out / "experiment.json", json.dumps(
        {"segments": sorted({*earlier, *segments}), "runs": runs, "seed": seed,
         "config": config.to_dict()}, indent=2))
    rows, fresh = [], False
    for s in segments:
        for r in range(1, runs + 1):
            path = out / f"segments-{s}" / f"run-{r}"
            fresh = not (path / "replay.json").exists()
            rows.append(_one_run(config, s, r, run_seed(seed, s, r), evaluator, path, log,
                                 times))
            if fresh:  # an experiment stopped later still has the tables of what finished
                write_tables(_finished_rows(out), out)
    if not fresh:  # (else the last run has just written them)
        write_tables(_finished_rows(out), out)
    return rows


def _per_run(data: dict[str, Any]) -> dict[str, Any]:
    """A config as experiment.json keeps it, less what each run sets for itself."""
    config = LabConfig.from_dict(data).to_dict()
    config["body"].pop("segments")
    config["ga"].pop("seed")
    if config["genome"]["encoding"] == "direct":  # the wave genes' settings do not apply
        config["genome"] = {"encoding": "direct"}
    return config


def _earlier_segments(out: Path, config: LabConfig, seed: int) -> list[int]:
    """The segment counts already in ``out``; refuses an experiment made otherwise."""
    path = out / "experiment.json"
    if not path.exists():
        return []
    try:
        earlier = json.loads(path.read_text())
        theirs, ours = _per_run(earlier["config"]), _per_run(config.to_dict())
        segments = [int(s) for s in earlier["segments"]]
        their_seed = int(earlier["seed"])
    except (ValueError, KeyError, TypeError) as exc:
        raise RunError(f"{path} is not an experiment's record ({exc}); give a new --out") \
            from None
    if their_seed != seed:
        raise RunError(f"{out} holds an experiment with --seed {their_seed}, not {seed}; "
                       "give a new --out")
    for section, values in ours.items():
        for key, value in values.items():
            if theirs[section].get(key) != value:
                raise RunError(f"{out} holds an experiment with {section}.{key} = "
                               f"{theirs[section].get(key)!r}, not {value!r}; give a new --out")
    return segments


def _finished_rows(out: Path) -> list[dict[str, Any]]:
    """Every finished run under ``out``, by segment count and run."""
    rows = [json.loads(p.read_text()) for p in out.glob("segments-*/run-*/replay.json")]
    return sorted(rows, key=lambda r: (r["segments"], r["run"]))


def _one_run(config: LabConfig, segments: int, run: int, seed: int, evaluator: Evaluator,
             path: Path, log: TextIO, times: Sequence[float]) -> dict[str, Any]:
    done = path / "replay.json"
    label = f"{segments} segments, run {run} (seed {seed})"
    if done.exists():
        row: dict[str, Any] = json.loads(done.read_text())
        missing = [t for t in times if f"{t:g}" not in row["distance"]]
        if missing:  # asked for more replay times than were recorded: replay again
            row.update(replay_distances((path / "best.yaml").read_text(), times))
            write_atomic(done, json.dumps(row, indent=2))
        print(f"{label}: done earlier", file=log)
        return row
    cfg = config.with_overrides({"body.segments": segments, "ga.seed": seed})
    if (path / "checkpoint.npz").exists():
        ev = Evolution.resume(path, evaluator)
        print(f"{label}: resuming at generation {ev.generation}", file=log)
    else:
        ev = Evolution(cfg, evaluator, path)
        print(f"{label}: starting", file=log)
    with ev:
        bar = ProgressBar(ev.config.ga.generations, log)
        while not ev.finished:
            bar.begin(ev.generation + 1)
            before = ev.evaluations
            stats = ev.step(bar.update)
            if log.isatty() or stats.generation % 10 == 0 or ev.finished:
                bar.end(stats, ev.evaluations - before)
    row = {"segments": segments, "run": run, "seed": seed,
           **replay_distances((path / "best.yaml").read_text(), times)}
    write_atomic(done, json.dumps(row, indent=2))
    d = row["distance"]
    print(f"{label}: best replayed: {d['20']:.1f} / {d['40']:.1f} / {d['60']:.1f} at "
          "20 / 40 / 60 s", file=log)
    return row


def _spread(values: list[float]) -> tuple[float, float]:
    return statistics.mean(values), statistics.stdev(values) if len(values) > 1 else 0.0


def write_tables(rows: list[dict[str, Any]], out: Path) -> None:
    """runs.csv, table3.csv, table3.md and (with matplotlib) table3.png."""
    runs = io.StringIO()
    w = csv.writer(runs)
    keys = sorted({k for r in rows for k in r["distance"]}, key=float)
    w.writerow(["segments", "run", "seed", "fitness", *(f"d{k}" for k in keys)])
    for r in rows:
        w.writerow([r["segments"], r["run"], r["seed"], repr(r["fitness"]),
                    *(repr(r["distance"][k]) if k in r["distance"] else "" for k in keys)])
    write_atomic(out / "runs.csv", runs.getvalue())

    table = io.StringIO()
    w = csv.writer(table)
    w.writerow(["segments", "runs", "d20_mean", "d20_sd", "d40_mean", "d40_sd", "d60_mean",
                "d60_sd", "paper_d20", "paper_d40", "paper_d60"])
    md = ["| segments | runs | 20 s | 40 s | 60 s | paper 20 s | paper 40 s | paper 60 s |",
          "|---:|---:|---:|---:|---:|---:|---:|---:|"]
    summary = {}
    for s in sorted({r["segments"] for r in rows}):
        mine = [r for r in rows if r["segments"] == s]
        stats = [_spread([r["distance"][k] for r in mine]) for k in ("20", "40", "60")]
        paper = PAPER_TABLE3.get(s, ("", "", ""))
        summary[s] = stats
        w.writerow([s, len(mine), *(f"{v:.6g}" for st in stats for v in st), *paper])
        md.append(f"| {s} | {len(mine)} | " + " | ".join(f"{m:.1f} ± {sd:.1f}" for m, sd in stats)
                  + " | " + " | ".join(str(p) if p != "" else "–" for p in paper) + " |")
    write_atomic(out / "table3.csv", table.getvalue())
    write_atomic(out / "table3.md", "Distance of each run's best (mean ± sd over runs) beside "
                 "the paper's Table 3.\n\n" + "\n".join(md) + "\n")
    _plot(summary, out / "table3.png")


def _plot(summary: dict[int, list[tuple[float, float]]], path: Path) -> None:
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return  # the tables carry the numbers; the plot needs the [plot] extra
    fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=120)
    for k, (s, stats) in enumerate(sorted(summary.items())):
        colour = f"C{k}"
        means = [m for m, _ in stats]
        sds = [sd for _, sd in stats]
        ax.errorbar(TIMES, means, yerr=sds, color=colour, marker="o", capsize=3,
                    label=f"{s} segments")
        if s in PAPER_TABLE3:
            ax.plot(TIMES, PAPER_TABLE3[s], color=colour, marker="x", linestyle=":",
                    markersize=9)
    ax.plot([], [], "kx:", label="paper (Table 3)")
    ax.set_xlabel("simulated time (s)")
    ax.set_ylabel("distance travelled")
    ax.set_xticks(TIMES)
    save_figure(fig, ax, path)


def save_figure(fig: Any, ax: Any, path: Path) -> None:
    """Grid, legend and layout as every figure of the lab has them; the PNG written whole."""
    import matplotlib.pyplot as plt

    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    write_atomic(path, buf.getvalue())
