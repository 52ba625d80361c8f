"""Pilot (issue 34): the wave genes' initial-state rule. The full runs' ``linear`` rule gives a
middle segment the mean of the two ends' states, which is no state either end had; at 8
segments the wave GA ends near fitness 3 against the direct GA's 27. Does ``alternate``
(a, b, a, b, ...: every segment starts from one of the 2-segment genome's states) do better?

    .venv/bin/python docs/results/search/pilot_wave_states.py           # resumable
    .venv/bin/python docs/results/search/pilot_wave_states.py --table   # finished runs only

The paper's GA (150 generations would be the full budget; 30 of 100 here, 2,130
evaluations, the "faster" goal's horizon), Box2D, ``original``, 4 and 8 segments, portable
numerics, the pilot seeds the full runs leave out (9001-9003). At 4 segments the direct
genes' runs on these seeds are pilot_ga_population.py's population 100. Runs go to
pilot-wave-states/segments-N/<rule>/seed-S; the table to pilot-wave-states.md and .csv."""

from __future__ import annotations

from pathlib import Path

from pilot_runs import cells, evolve_and_replay, measured, run_pairs, write_tables

HERE = Path(__file__).parent
OUT = HERE / "pilot-wave-states"
SEEDS = (9001, 9002, 9003)
SEGMENTS = (4, 8)
RULES = ("linear", "alternate", "direct")  # direct: the genes the wave runs are measured against
GENERATIONS = 30
HORIZONS = (1000, 2100)


def path(segments: int, rule: str, seed: int) -> Path:
    if rule == "direct" and segments == 4:  # the same run: the population pilot's
        return HERE / "pilot-ga-population" / "pop-100" / f"seed-{seed}"
    return OUT / f"segments-{segments}" / rule / f"seed-{seed}"


def run(segments: int, rule: str, seed: int) -> None:
    genes = ["--encoding", "direct"] if rule == "direct" else \
        ["--encoding", "wave", "--wave-states", rule]
    evolve_and_replay(path(segments, rule, seed), [
        "--config", "original", "--engine", "box2d", "--segments", str(segments), *genes,
        "--generations", str(GENERATIONS), "--seed", str(seed)])


def table(rows: list[dict[str, object]]) -> list[str]:
    lines = ["# The wave genes' initial-state rule (issue 34)", "",
             "Made by `python docs/results/search/pilot_wave_states.py`. The paper's GA, 30 "
             "generations of 100 (2,130 evaluations), Box2D, `original`.", "",
             "| segments | genes | " + " | ".join(f"seed {s} @2,100" for s in SEEDS) +
             " | median @1,000 | median @2,100 | median 60 s distance |",
             "|---:|---|" + "---:|" * (len(SEEDS) + 3)]
    for segments in SEGMENTS:
        for rule in RULES:
            mine = [r for r in rows if r["segments"] == segments and r["rule"] == rule]
            if len(mine) < len(SEEDS):
                continue
            genes = "direct" if rule == "direct" else f"wave, {rule}"
            lines.append(f"| {segments} | {genes} | {cells(mine)} |")
    return lines


def main() -> None:
    jobs = [(g, r, s) for g in SEGMENTS for s in SEEDS for r in RULES]
    run_pairs(run, jobs)
    rows = [{"segments": g, "rule": r, "seed": s, **measured(path(g, r, s), HORIZONS)}
            for g, r, s in jobs if (path(g, r, s) / "replay.json").exists()]
    write_tables(OUT, rows, table(rows))


if __name__ == "__main__":
    main()
