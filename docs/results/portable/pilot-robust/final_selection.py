"""Issue 35's robust fitness, a pilot that runs no search: is a champion that holds under
jitter already in the final population, to be picked after the run? For each pilot run
here (2 segments, Box2D, portable numerics, 60 generations), its last generation's elites
(the checkpoint's 30 best) each walk 60 s under 20 copies jittered by 1e-9 (drawn with
seed 1, copies no fitness has seen); the elite whose worst copy walks furthest is picked;
then it and the run's own champion walk under 20 more copies (seed 2), and their spread
there, (max - min) / median, and the copies within 5 % of their own distance are counted.
Writes final-selection.md and final-selection.json here (the picked genomes with them).

    .venv/bin/python docs/results/portable/pilot-robust/final_selection.py

The checkpoints it reads are not committed (they are the runs' resumable state): it runs
where the runs were made; its record holds the picked genomes, so the numbers can be
checked with ``replay --jitter``."""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
VARIANTS = ("plain-60s", "robust-60s", "robust-60s-k4-drawn", "robust-60s-k4-drawn-worst")
SELECT, TEST = 1, 2  # the copies' seeds: picked on the first 20, measured on the next
JITTER, COPIES, SECONDS = 1e-9, 20, 60.0


def runs(variant: str) -> list[Path]:
    return sorted(p.parent for p in (HERE / variant).glob("**/run-*/checkpoint.npz")
                  if (p.parent / "replay.json").exists())


def measure(run: Path) -> dict[str, object]:
    """The run's elites under the selection copies, and the picked one's and the champion's
    spread under the test copies (in a process with the runs' pinned numerics)."""
    from creepture_lab import load_genome, simulate
    from creepture_lab.model.genome import Genome

    saved = load_genome(run / "best.yaml")
    config = saved.config.with_value("fitness.jitters", 0)
    arrays = np.load(run / "checkpoint.npz")
    elites = [Genome(w, s) for w, s in zip(arrays["weights"][:config.ga.elites],
                                           arrays["states"][:config.ga.elites])]

    def walks(genomes: list[Genome]) -> list[float]:
        return [r.distances[SECONDS] for r in simulate(genomes, config, (SECONDS,))]

    def under(genome: Genome, seed: int) -> dict[str, object]:
        own, copies = walks([genome])[0], walks(genome.jittered(JITTER, COPIES, seed))
        return {"own": own, "spread": (max(copies) - min(copies)) / statistics.median(copies),
                "near": sum(abs(c - own) <= 0.05 * abs(own) for c in copies)}

    worst = [min(walks(g.jittered(JITTER, COPIES, SELECT))) for g in elites]
    pick = int(np.argmax(worst))
    chosen = elites[pick]
    return {"run": str(run.relative_to(HERE)), "picked_rank": pick,
            "picked_worst_selection": worst[pick], "picked": under(chosen, TEST),
            "champion": under(saved.genome, TEST),
            "picked_genome": {"weights": chosen.weights.tolist(),
                              "initial_state": chosen.initial_state.tolist()}}


def table(rows: list[dict]) -> list[str]:
    lines = ["| fitness | run | champion: 60 s, spread %, near | picked elite (rank): 60 s, "
             "spread %, near |", "|---|---|---|---|"]
    for r in rows:
        c, p = r["champion"], r["picked"]
        lines.append(f"| {r['variant']} | {r['run'].split('/', 1)[1]} | {c['own']:.1f}, "
                     f"{100 * c['spread']:.1f}, {c['near']}/20 | ({r['picked_rank'] + 1}) "
                     f"{p['own']:.1f}, {100 * p['spread']:.1f}, {p['near']}/20 |")
    return lines


def main() -> None:
    if "--measure" in sys.argv:  # the worker: run paths in, rows out
        print(json.dumps([measure(Path(p)) for p in json.loads(sys.stdin.read())]))
        return
    from creepture_lab.runs.pinning import pinned_environ

    jobs = [(v, r) for v in VARIANTS for r in runs(v)]
    proc = subprocess.run([sys.executable, __file__, "--measure"],
                          input=json.dumps([str(r) for _, r in jobs]),
                          env=pinned_environ(os.environ), capture_output=True, text=True,
                          check=True)
    rows = [{"variant": v, **row} for (v, _), row in zip(jobs, json.loads(proc.stdout))]
    (HERE / "final-selection.json").write_text(json.dumps(rows, indent=1) + "\n")
    lines = table(rows)
    (HERE / "final-selection.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
