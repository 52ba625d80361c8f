"""Build the tables and figures of docs/notebook.md from the experiments under docs/results/.

    python docs/results/summarize.py

Reads each experiment's runs.csv (written by ``creepture-lab experiment``) and replays the
committed best genomes where a table needs more (300 s, other terrains): every number it
prints can be reproduced with ``creepture-lab replay DIR/segments-S/run-R/best.yaml``.
Writes docs/results/summary.json, docs/results/distance-300s.png and
docs/results/robustness.md, and prints the Markdown tables.
"""

from __future__ import annotations

import csv
import functools
import json
import statistics
from pathlib import Path
from typing import Any

import numpy as np
from minutes import recorded  # this folder's minutes.py

import creepture_lab as cl

HERE = Path(__file__).resolve().parent
ORIGINAL_RERUN = {  # model.md: the original C++ program rerun, 3 seeds each
    "Table 2 as written": {2: (62, 112, 157), 3: (58, 85, 101), 4: (62, 91, 108),
                           5: (49, 58, 58)},
    "its main program's settings": {2: (51, 111, 153), 3: (42, 95, 128), 4: (38, 82, 102),
                                    5: (27, 51, 65)},
}
FIDELITY = [("box2d", "paper", "box2d-paper"), ("box2d", "original", "box2d-original"),
            ("box2d", "original-main", "box2d-original-main"),
            ("pymunk", "paper", "pymunk-paper")]


def runs(experiment: str) -> list[dict[str, float]]:
    path = HERE / experiment / "runs.csv"
    if not path.exists():
        return []
    with open(path) as f:
        return [{k: float(v) for k, v in row.items() if v != ""} for row in csv.DictReader(f)]


def by_segments(rows: list[dict[str, float]]) -> dict[int, list[dict[str, float]]]:
    out: dict[int, list[dict[str, float]]] = {}
    for r in rows:
        out.setdefault(int(r["segments"]), []).append(r)
    return dict(sorted(out.items()))


def mean_sd(values: list[float]) -> tuple[float, float]:
    return statistics.mean(values), statistics.stdev(values) if len(values) > 1 else 0.0


def cell(values: list[float]) -> str:
    m, sd = mean_sd(values)
    return f"{m:.1f} ± {sd:.1f}"


def fidelity_table() -> tuple[str, dict]:
    head = ("| segments | time | paper (Table 3) | original code rerun (Table 2 as written) | "
            "original code rerun (main settings) | " +
            " | ".join(f"{engine} `{preset}`" for engine, preset, _ in FIDELITY) + " |")
    lines = [head, "|" + "---:|" * (5 + len(FIDELITY))]
    data: dict = {}
    for s in (2, 3, 4, 5):
        for k, t in enumerate(("20", "40", "60")):
            row = [str(s), f"{t} s", str(cl.PAPER_TABLE3[s][k]),
                   *(str(v[s][k]) for v in ORIGINAL_RERUN.values())]
            for _, _, exp in FIDELITY:
                group = by_segments(runs(exp)).get(s, [])
                values = [r[f"d{t}"] for r in group]
                row.append(cell(values) if values else "–")
                if values:
                    data.setdefault(exp, {}).setdefault(s, {})[t] = mean_sd(values)
            lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines), data


def within_rerun(data: dict) -> str:
    """box2d `original` against the original code's rerun (Table 2 as written): is the
    rerun's mean within one sd of ours, at each time?"""
    out = []
    for s, times in data.get("box2d-original", {}).items():
        for k, t in enumerate(("20", "40", "60")):
            m, sd = times[t]
            ref = ORIGINAL_RERUN["Table 2 as written"][s][k]
            out.append(f"{s} segments {t} s: {m:.1f} ± {sd:.1f} vs {ref} "
                       f"({'within' if abs(m - ref) <= sd else 'outside'} one sd)")
    return "\n".join(out)


def ratios(group: list[dict[str, float]], key: str) -> str:
    """Each run's distance at ``key`` over its 60 s distance, where it was replayed that far.
    nan: the best was no longer valid then; every such case here (checked) walked off the
    ground's end at x = 1500 (model.md), which only a gait that kept going can."""
    return ", ".join("off the ground's end" if np.isnan(r[key]) else
                     f"{r[key] / r['d60']:.2f}" for r in group if key in r)


def stall_table(experiment: str) -> str:
    rows = runs(experiment)
    far = any("d600" in r for r in rows)  # a d600 / d60 column where replayed that far
    lines = ["| segments | runs | 20 s | 60 s | 120 s | 300 s | d300 / d60 (each run) |"
             + (" d600 / d60 (each run) |" if far else ""),
             "|---:|---:|---:|---:|---:|---:|---|" + ("---|" if far else "")]
    for s, group in by_segments(rows).items():
        lines.append(f"| {s} | {len(group)} | " + " | ".join(
            cell([r[f"d{t}"] for r in group]) if all(f"d{t}" in r for r in group) else "–"
            for t in ("20", "60", "120", "300")) + f" | {ratios(group, 'd300')} |"
            + (f" {ratios(group, 'd600')} |" if far else ""))
    return "\n".join(lines)


NEVER_STALL_PILOTS = {  # name: (what it is, where its runs are)
    "A": ("pymunk `paper`, fixed 60 s window, worst of 3 parts", "pilots/never-stall-A"),
    "A (seed 2014)": ("the same, on the full runs' seeds", "pilots/never-stall-A-2014"),
    "B": ("pymunk `paper`, a 20-60 s window drawn per generation", "pilots/never-stall-B"),
    "C": ("pymunk `paper`, a 30-90 s window drawn per generation", "pilots/never-stall-C"),
    "D": ("A with joint-position feedback, k = 1", "pilots/never-stall-D"),
    "E": ("A on Box2D with the `original` preset", "pilots/never-stall-E"),
    "G": ("E with a 120 s window, worst of 4 parts", "pilots/never-stall-G"),
    "H": ("E with the worst of 6 parts (10 s each)", "pilots/never-stall-H"),
    "K": ("G with a 300 s window, worst of 10 parts", "pilots/never-stall-K"),
    "S": ("G with the servo drive (gain 10, span 150)", "never-stall"),
    "T": ("S with span 300", "pilots/never-stall-T"),
    "U": ("S with span 100", "pilots/never-stall-U"),
    "V": ("S with gain 20", "pilots/never-stall-V"),
    "W": ("S with mutation rate 0.05", "pilots/never-stall-W"),
    "X": ("W with the paper's state mutation (+-0.1)", "pilots/never-stall-X"),
    "Y": ("X with the paper's two-point crossover", "pilots/never-stall-Y"),
    "S (seed 2015)": ("S on three more seeds", "pilots/never-stall-S-2015"),
    "X (seed 2015)": ("X on the same three", "pilots/never-stall-X-2015"),
}


FULL_RUNS = ("pilots/never-stall-G", "never-stall")  # pilots whose full runs have a table


def pilot_table() -> str:
    """Every never-stall pilot's runs: its 60 s distance, d300 / d60 and (where replayed that
    far) d600 / d60, run by run."""
    lines = ["| pilot | what | segments | d60 (each run) | d300 / d60 (each run) "
             "| d600 / d60 |", "|---|---|---:|---|---|---|"]
    for name, (what, exp) in NEVER_STALL_PILOTS.items():
        for s, group in by_segments(runs(exp)).items():
            if exp in FULL_RUNS and s != 2:
                continue  # G's and S's pilots are their full runs' 2 segments
            d60 = ", ".join(f"{r['d60']:.1f}" for r in group)
            lines.append(f"| {name} | {what} | {s} | {d60} | {ratios(group, 'd300')} | "
                         f"{ratios(group, 'd600') or '–'} |")
    return "\n".join(lines)


NEAR_LIMIT = np.radians(10.0)  # a joint this close to its stop is "at the limit"


def limit_swings(best: Path) -> tuple[float, int, int]:
    """A best replayed to 300 s on its own config: d300 / d60, and how many of its joints
    swing from limit to limit in the first minute (within NEAR_LIMIT of both stops for at
    least 2 % of the ticks each)."""
    config, ev = recorded(best)
    assert ev.joint_angles is not None
    limit = np.radians(config.body.joint_limit)
    first = ev.joint_angles[: round(60.0 / config.world.step)]
    low = (first < -limit + NEAR_LIMIT).mean(axis=0)
    high = (first > limit - NEAR_LIMIT).mean(axis=0)
    both = int((np.minimum(low, high) >= 0.02).sum())
    return ev.distances[300.0] / ev.distances[60.0], both, first.shape[1]


def limits_table() -> str:
    """Does a gait keep going when its joints swing limit to limit (the stop resets the
    posture every cycle), and stall when one swings inside its range (and may drift)?"""
    lines = ["| pilot | segments | run | d300 / d60 | joints reaching both limits in 0-60 s |",
             "|---|---:|---:|---:|---:|"]
    for name, (_, exp) in NEVER_STALL_PILOTS.items():
        for s, paths in bests(exp).items():
            for path in paths:
                ratio, both, joints = limit_swings(path)
                run = path.parent.name.split("-")[1]
                lines.append(f"| {name} | {s} | {run} | {ratio:.2f} | {both} of {joints} |")
    return "\n".join(lines)


@functools.cache  # the feedback and robustness tables replay the same bests
def replay_at(best: Path, seconds: float, **overrides: object) -> float:
    saved = cl.load_genome(best)
    config = saved.config.with_overrides(overrides) if overrides else saved.config
    return cl.simulate([saved.genome], config, times=(seconds,))[0].distances[seconds]


def by_segment_count(bests: list[Path]) -> dict[int, list[Path]]:
    """Best genomes grouped by their run's segments-S folder."""
    out: dict[int, list[Path]] = {}
    for path in sorted(bests):
        out.setdefault(int(path.parent.parent.name.split("-")[1]), []).append(path)
    return out


def bests(experiment: str) -> dict[int, list[Path]]:
    """The finished runs' best genomes (replay.json is the last thing a run writes)."""
    return by_segment_count([done.with_name("best.yaml") for done in
                             (HERE / experiment).glob("segments-*/run-*/replay.json")])


UNSEEN = (1, 2, 3, 4, 5)  # rough ground the gaits never saw: other terrain seeds


def on_terrains(best: Path, terrain: str = "") -> dict[str, float]:
    """A best's 60 s distance on rough ground (seed 0: a rough-evolved gait's own), on
    unseen rough (the mean over UNSEEN terrain seeds) and on flat ground; ``terrain``
    replays it on rough whatever it was evolved on."""
    rough = {"world.terrain": terrain} if terrain else {}
    return {"rough": replay_at(best, 60.0, **rough),
            "unseen rough": statistics.mean(
                replay_at(best, 60.0, **rough, **{"world.terrain_seed": k}) for k in UNSEEN),
            "flat": replay_at(best, 60.0, **{"world.terrain": "flat"})}


def reflexes(best: Path) -> int:
    """How many of a best's CPGs get feedback: all with a shared gain, those with a nonzero
    self-weight w_ii when the gain is evolved."""
    saved = cl.load_genome(best)
    if saved.config.cpg.feedback == "none":
        return 0
    if saved.config.cpg.feedback_gains == "shared":
        return saved.genome.num
    return int(np.count_nonzero(np.diag(saved.genome.weights)))


def rough_pilot_table() -> str:
    """Round 2 (one rough ground, seed 0), round 3 (a new one each generation), round 4
    (round 2's events with the gain evolved per CPG, from a random start and from zero) and
    round 5 (a phase reset, its gain evolved per CPG); "its rough ground" is the one its best
    was measured on."""
    lines = ["| round | feedback | runs | on its rough ground | on unseen rough ground | on flat "
             "| CPGs with a reflex |", "|---:|---|---:|---|---|---|---|"]
    for rnd, form in [(2, f) for f in ("none", "events", "joint-position", "joint-angle")] + \
            [(3, "none"), (3, "events"), (4, "events-evolved"), (4, "events-from-zero"),
             (5, "reset-evolved")]:
        paths = [p for group in bests(f"pilots/rough{rnd}-{form}").values() for p in group]
        rows = [on_terrains(p) for p in paths]
        if rows:
            num = cl.load_genome(paths[0]).genome.num
            lines.append(f"| {rnd} | {form} | {len(rows)} | " + " | ".join(
                ", ".join(f"{r[t]:.1f}" for r in rows) for t in rows[0]) + " | " +
                ", ".join(f"{reflexes(p)} of {num}" for p in paths) + " |")
    return "\n".join(lines)


STEP_HEIGHTS = (1.5, 1.0, 2.0)  # the steps pilot's own height first


def steps_pilot_table() -> str:
    """The steps pilot's bests (steps 1.5 high every 10) replayed for 60 s on steps of each
    height in STEP_HEIGHTS and on flat ground."""
    lines = ["| feedback | runs | " + " | ".join(f"on steps {h:g} high" for h in STEP_HEIGHTS)
             + " | on flat | CPGs with a reflex |", "|---|---:|" + "---|" * 5]
    for form in ("none", "events-evolved"):
        paths = [p for group in bests(f"pilots/steps-{form}").values() for p in group]
        if not paths:
            continue
        num = cl.load_genome(paths[0]).genome.num
        cells = [", ".join(f"{replay_at(p, 60.0, **{'world.stair_height': h}):.1f}"
                           for p in paths) for h in STEP_HEIGHTS]
        cells.append(", ".join(f"{replay_at(p, 60.0, **{'world.terrain': 'flat'}):.1f}"
                               for p in paths))
        lines.append(f"| {form} | {len(paths)} | " + " | ".join(cells) + " | " +
                     ", ".join(f"{reflexes(p)} of {num}" for p in paths) + " |")
    return "\n".join(lines)


def continued(experiment: str, generations: int) -> dict[int, list[Path]]:
    """Like bests(), for runs continued with ``evolve --resume``: those whose history has
    reached ``generations``."""
    def reached(history: Path) -> bool:
        last = history.read_text().rstrip().rsplit("\n", 1)[-1].split(",")[0]
        return last.isdigit() and int(last) >= generations

    return by_segment_count([h.with_name("best.yaml") for h in
                             (HERE / experiment).glob("segments-*/run-*/history.csv")
                             if reached(h)])


def feedback_table(plain: dict[int, list[Path]] | None = None,
                   fed: dict[int, list[Path]] | None = None) -> tuple[str, dict]:
    """Rough terrain: with feedback against without, at 60 s on rough (its own and unseen)
    and on flat ground (by default the comparison's runs, 60 generations)."""
    terrains = ("rough", "unseen rough", "flat")
    lines = ["| segments | " + " | ".join(f"on {t}: no feedback | feedback | change"
                                         for t in terrains) + " |", "|---:" * 10 + "|"]
    data: dict = {}
    plain = bests("rough/plain") if plain is None else plain
    fed = bests("rough/feedback") if fed is None else fed
    for s in sorted(set(plain) & set(fed)):
        if len(plain[s]) != len(fed[s]):
            continue  # a segment count still running
        a = [on_terrains(p) for p in plain[s]]
        b = [on_terrains(p) for p in fed[s]]
        cells = []
        for t in terrains:
            x, y = [r[t] for r in a], [r[t] for r in b]
            data.setdefault(s, {})[t] = (x, y)
            change = statistics.mean(y) / statistics.mean(x) - 1
            cells += [cell(x), cell(y), f"{100 * change:+.0f} %"]
        lines.append(f"| {s} | " + " | ".join(cells) + " |")
    return "\n".join(lines), data


def robustness_table() -> str:
    """Gaits evolved on each terrain, replayed on each terrain (mean distance at 60 s)."""
    evolved = {"flat (never-stall: S)": "never-stall",
               "flat (G)": "pilots/never-stall-G", "rough": "rough/plain",
               "rough, with feedback": "rough/feedback", "slope": "slope"}
    lines = ["| evolved on | segments | on flat | on rough (seed 0) | on unseen rough "
             "(seeds 1-5) | on slope (5°) |", "|---|---:|---:|---:|---:|---:|"]
    for name, exp in evolved.items():
        for s, paths in bests(exp).items():
            if s not in (2, 4, 6):
                continue
            rows = [{**on_terrains(p, "rough"), "slope": replay_at(
                p, 60.0, **{"world.terrain": "slope", "world.slope_angle": 5.0})}
                for p in paths]
            lines.append(f"| {name} | {s} | " + " | ".join(
                cell([r[t] for r in rows]) for t in ("flat", "rough", "unseen rough", "slope"))
                + " |")
    return "\n".join(lines)


def distance_curves(path: Path) -> None:
    """Mean distance against time, to 300 s, per segment count and variant."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    variants = {"paper's settings, pymunk (20 s window)": "pymunk-paper",
                "`original` preset, box2d (20 s window)": "box2d-original",
                "G (pilot, then full runs): box2d `original`, 120 s, worst of 4":
                    "pilots/never-stall-G",
                "pilot A: pymunk `paper`, 60 s, worst of 3": "pilots/never-stall-A-2014",
                "pilot E: box2d `original`, 60 s, worst of 3": "pilots/never-stall-E",
                "K (pilot, then full runs): box2d `original`, 300 s, worst of 10":
                    "pilots/never-stall-K",
                "never-stall (S: G with the servo drive)": "never-stall",
                "rough terrain, feedback (replayed on flat)": "rough/feedback",
                "rough terrain, no feedback (replayed on flat)": "rough/plain"}
    variants = {k: v for k, v in variants.items() if bests(v)}
    times = np.arange(5.0, 301.0, 5.0)
    segments = sorted({s for exp in variants.values() for s in bests(exp)})
    cols = 2 if len(segments) == 4 else min(3, len(segments))
    rows = -(-len(segments) // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4 * cols, 3.3 * rows + 1.0), dpi=110,
                             sharex=True, squeeze=False)
    for ax in axes.ravel()[len(segments):]:
        ax.set_visible(False)
    for ax, s in zip(axes.ravel(), segments):
        for k, (label, exp) in enumerate(variants.items()):
            paths = bests(exp).get(s, [])
            if not paths:
                continue
            curves = []
            for p in paths:
                saved = cl.load_genome(p)
                config = saved.config.with_value("world.terrain", "flat")
                d = cl.simulate([saved.genome], config, times=tuple(times))[0].distances
                curves.append([d[t] for t in times])
            mean = np.mean(curves, axis=0)
            ax.plot(times, mean, color=f"C{k}", label=label)
            for c in curves:
                ax.plot(times, c, color=f"C{k}", alpha=0.25, linewidth=0.8)
        if s in cl.PAPER_TABLE3:
            ax.plot((20, 40, 60), cl.PAPER_TABLE3[s], "kx", label="paper (Table 3)")
        ax.set_title(f"{s} segments")
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("simulated time (s)")
    for ax in axes[:, 0]:
        ax.set_ylabel("distance")
    by_label: dict[str, Any] = {}  # one legend entry per variant, from whichever panel
    for ax in axes.ravel():
        for h, label in zip(*ax.get_legend_handles_labels()):
            by_label.setdefault(label, h)
    fig.legend(list(by_label.values()), list(by_label), loc="lower center", ncol=2, fontsize=8)
    fig.tight_layout(rect=(0, 0.15, 1, 1))
    fig.savefig(path)


def main() -> None:
    fidelity, data = fidelity_table()
    print("## Fidelity: Table 3\n\n" + fidelity + "\n")
    print(within_rerun(data) + "\n")
    print("## Never-stall pilots\n\n" + pilot_table() + "\n")
    print("## Never stalls (S)\n\n" + stall_table("never-stall") + "\n")
    print("## Never stalls, G's full runs\n\n" + stall_table("pilots/never-stall-G") + "\n")
    print("## Never stalls, K's full runs\n\n" + stall_table("pilots/never-stall-K") + "\n")
    print("## Joints at their limits\n\n" + limits_table() + "\n")
    print("## Feedback pilots on rough ground\n\n" + rough_pilot_table() + "\n")
    print("## Steps pilot\n\n" + steps_pilot_table() + "\n")
    feedback, fdata = feedback_table()
    print("## Feedback on rough ground\n\n" + feedback + "\n")
    plain_120 = continued("rough-120/plain", 120)
    longer, _ = feedback_table(plain_120, continued("rough-120/feedback", 120))
    print("## Feedback on rough ground, 120 generations\n\n" + longer + "\n")
    longer, _ = feedback_table(plain_120, continued("rough-120/servo", 120))
    print("## The servo drive on rough ground, 120 generations\n\n" + longer + "\n")
    servo = bests("pilots/rough-servo")
    on_rough, _ = feedback_table(fed=servo)  # against the comparison's runs without feedback
    print("## The servo drive on rough ground (\"feedback\": servo)\n\n" + on_rough + "\n")
    searched, _ = feedback_table(bests("pilots/rough-plain-X"), bests("pilots/rough-servo-X"))
    print("## The servo drive on rough ground, X's search\n\n" + searched + "\n")
    events, _ = feedback_table(servo, bests("pilots/rough-servo-events"))
    print("## Contact events on the servo drive, rough ground\n\n" + events + "\n")
    robust = robustness_table()
    print("## Robustness\n\n" + robust + "\n")
    (HERE / "robustness.md").write_text(robust + "\n")
    distance_curves(HERE / "distance-300s.png")
    (HERE / "summary.json").write_text(json.dumps(
        {"fidelity": {k: {str(s): v for s, v in d.items()} for k, d in data.items()},
         "feedback": {str(s): v for s, v in fdata.items()}}, indent=1))


if __name__ == "__main__":
    main()
