"""Pilot (issue 34): HybrID (Clune et al., IEEE TEC 2011): wave genes until they stall, then
direct genes from their best. The full runs with alternating wave states lead the direct GA
at 2,100 evaluations and stall there (+2.2 at 8 segments from 2,100 to 10,530, while the
direct GA climbs from 10.3 to 25.9). Does switching to direct genes at the stall keep the
lead to the full budget?

    .venv/bin/python docs/results/search/pilot_hybrid.py           # resumable
    .venv/bin/python docs/results/search/pilot_hybrid.py --table   # finished runs only

The paper's GA, Box2D, ``original``, portable numerics, the pilot seeds the full runs leave
out (9001-9003), at 4, 6 and 8 segments. Three arms at the GA's budget (the wave genes
alone are the full runs' ``ga-wave-alternate``):
- ``direct``: 150 generations of direct genes (10,530 evaluations);
- ``hybrid``: 30 generations of wave genes with alternating states (2,130 evaluations,
  where the wave runs stall; at 4 and 8 segments pilot_wave_states.py's runs), then 119
  generations of direct genes (8,360) started from that best (``evolve --from``: member 0 of
  the first generation, the rest drawn): 10,490 in all;
- ``carried``: the same switch by ``genome.switch_after: 30``, which hands the direct GA
  the whole expanded population with its fitness, nothing evaluated again: 150 generations,
  10,530 evaluations;
- ``stall`` (added 2026-12-24, a session later): the switch when the wave genes stall, by
  ``genome.switch_patience: 15`` (at the latest after 75 generations), to fresh direct
  genomes and the wave best (``switch_from: best``; the full runs' ``ga-hybrid-best``
  switches at 30). 15 because the full wave runs' best moves in jumps with flat stretches
  of up to 14 generations before their 30th (and at 10 they would switch by 11 on most).
Runs go to pilot-hybrid/segments-N/<arm>/seed-S (the hybrid's second half; its first in
``wave``); the table to pilot-hybrid.md and .csv."""

from __future__ import annotations

from pathlib import Path

from pilot_runs import (
    distance_60s,
    evolve_and_replay,
    horizon_table,
    measured,
    run_pairs,
    write_tables,
)

from creepture_lab.runs.run import read_history

HERE = Path(__file__).parent
OUT = HERE / "pilot-hybrid"
SEEDS = (9001, 9002, 9003)
SEGMENTS = (8, 6, 4)
ARMS = ("direct", "hybrid", "carried", "stall")
SWITCH = 30  # generations of wave genes: 2,130 evaluations, the stall of the full runs
HORIZONS = (1000, 2100, 10530)
WAVE = ["--encoding", "wave", "--wave-states", "alternate"]


def common(segments: int, seed: int) -> list[str]:
    return ["--config", "original", "--engine", "box2d", "--segments", str(segments),
            "--seed", str(seed)]


def wave_half(segments: int, seed: int) -> Path:
    """The hybrid's first half: the state pilot's run where it made one."""
    made = HERE / "pilot-wave-states" / f"segments-{segments}" / "alternate" / f"seed-{seed}"
    return made if made.exists() else OUT / f"segments-{segments}" / "wave" / f"seed-{seed}"


def path(segments: int, arm: str, seed: int) -> Path:
    return OUT / f"segments-{segments}" / arm / f"seed-{seed}"


def run(segments: int, arm: str, seed: int) -> None:
    args = common(segments, seed)
    if arm == "direct":
        evolve_and_replay(path(segments, arm, seed), [*args, "--generations", "150"])
    elif arm == "carried":
        evolve_and_replay(path(segments, arm, seed), [
            *args, *WAVE, "--switch-after", str(SWITCH), "--generations", "150"])
    elif arm == "stall":
        evolve_and_replay(path(segments, arm, seed), [
            *args, *WAVE, "--switch-after", "75", "--switch-patience", "15",
            "--switch-from", "best", "--generations", "150"])
    else:
        first = wave_half(segments, seed)
        evolve_and_replay(first, [*args, *WAVE, "--generations", str(SWITCH)])
        evolve_and_replay(path(segments, arm, seed), [
            *args, "--from", str(first / "best.yaml"), "--generations", str(150 - SWITCH - 1)])


def row(segments: int, arm: str, seed: int) -> dict[str, object]:
    out = path(segments, arm, seed)
    if arm != "hybrid":
        return {"segments": segments, "arm": arm, "seed": seed, **measured(out, HORIZONS)}
    first, second = read_history(wave_half(segments, seed) / "history.csv"), \
        read_history(out / "history.csv")
    offset = first[-1].evaluations
    curve = [(r.evaluations, r.best_fitness) for r in first] + \
        [(offset + r.evaluations, r.best_fitness) for r in second]
    within = {f"best@{h}": max(f for e, f in curve if e <= h) for h in HORIZONS}
    return {"segments": segments, "arm": arm, "seed": seed, **within,
            "distance_60s": distance_60s(out)}


def table(rows: list[dict[str, object]]) -> list[str]:
    intro = ["# HybrID: wave genes, then direct genes (issue 34)", "",
             "Made by `python docs/results/search/pilot_hybrid.py`. The paper's GA, Box2D, "
             "`original`, pilot seeds 9001-9003. hybrid: 30 generations of wave genes "
             "(alternating states), then 119 of direct genes from their best; carried: "
             "the same switch with the whole population (`genome.switch_after: 30`); stall: "
             "the switch once the wave best is 15 generations old (75 at the latest), to "
             "fresh genomes and the wave best.", ""]
    return horizon_table(intro, rows, ARMS, SEEDS, 10530, HORIZONS, SEGMENTS)


def main() -> None:
    jobs = [(g, a, s) for g in SEGMENTS for a in ARMS for s in SEEDS]
    run_pairs(run, jobs)
    rows = [row(g, a, s) for g, a, s in jobs if (path(g, a, s) / "replay.json").exists()]
    write_tables(OUT, rows, table(rows))


if __name__ == "__main__":
    main()
