"""Pilot (issue 34, "in the lab"): should the lab's default run use HybrID? The lab's
default is the ``paper`` preset (pymunk, 4 segments, the GA on direct genes); in 60 s its 2
workers evaluate about 6,900 genomes (100 generations), and the goal is the paper GA's
150-generation median on that config (47.1, docs/results/pymunk-paper). Does the GA on wave
genes with alternating states for 30 generations, then on direct genes with the population
carried (``genome.switch_after: 30``, the HybrID pilot's choice), get there in fewer
evaluations? And (a second round) with the direct genes started from fresh genomes and the
wave best (``genome.switch_from: best``)? And (a third round) with the switch once the wave
best is 15 generations old, at the latest after 75 (``genome.switch_patience: 15``)?

    .venv/bin/python docs/results/search/pilot_lab_default.py           # resumable
    .venv/bin/python docs/results/search/pilot_lab_default.py --table   # finished runs only

``paper``, 150 generations (10,530 evaluations), portable numerics, pilot seeds 9001-9003.
Runs go to pilot-lab-default/<arm>/seed-S; the table to pilot-lab-default.md and .csv."""

from __future__ import annotations

from pathlib import Path

from pilot_runs import evolve_and_replay, horizon_table, measured, run_pairs, write_tables

HERE = Path(__file__).parent
OUT = HERE / "pilot-lab-default"
SEEDS = (9001, 9002, 9003)
HYBRID = ["--encoding", "wave", "--wave-states", "alternate", "--switch-after", "30"]
STALL = [*HYBRID[:-1], "75", "--switch-patience", "15"]  # third round: at the stall
ARMS = {"direct": [], "hybrid": HYBRID,
        "hybrid-best": [*HYBRID, "--switch-from", "best"],  # added 2026-12-24, second round
        "hybrid-stall": STALL}
HORIZONS = (2100, 6930, 10530)  # 6,930: 100 generations, what the lab evaluates in 60 s
ANCHOR = 47.1  # the paper GA's median 150-generation champion on this config


def run(arm: str, seed: int) -> None:
    evolve_and_replay(OUT / arm / f"seed-{seed}", [
        "--config", "paper", "--engine", "pymunk", "--segments", "4", *ARMS[arm],
        "--generations", "150", "--seed", str(seed)])


def table(rows: list[dict[str, object]]) -> list[str]:
    intro = ["# The lab's default with HybrID (issue 34)", "",
             "Made by `python docs/results/search/pilot_lab_default.py`. `paper` (pymunk, 4 "
             "segments), pilot seeds 9001-9003. hybrid: `genome.switch_after: 30` on wave "
             "genes with alternating states; hybrid-best: the same, `genome.switch_from: best`; "
             "hybrid-stall: the switch once the wave best is 15 generations old (75 at the "
             "latest), the population carried. "
             f"The goal's anchor: {ANCHOR}.", ""]
    return horizon_table(intro, rows, ARMS, SEEDS, 6930, HORIZONS)


def main() -> None:
    jobs = [(a, s) for s in SEEDS for a in ARMS]
    run_pairs(run, jobs)
    rows = [{"arm": a, "seed": s, **measured(OUT / a / f"seed-{s}", HORIZONS)}
            for a, s in jobs if (OUT / a / f"seed-{s}" / "replay.json").exists()]
    write_tables(OUT, rows, table(rows))


if __name__ == "__main__":
    main()
