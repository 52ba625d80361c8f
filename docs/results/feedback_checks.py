"""Issue 10: three checks of why feedback does not pay on rough ground (docs/notebook.md).
Run from the repository: python docs/results/feedback_checks.py

1. The fourth and fifth pilot rounds' evolved-gain bests, replayed with their reflexes off
   (every w_ii = 0), and their CPGs' output swing without the body (no feedback).
2. The rough-evolved 4-segment gaits (no feedback) replayed with contact events at small
   gains: how fragile a gait is to any input.
3. How often contacts change (a chattering contact would make events noise, not rhythm).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from summarize import on_terrains  # this folder's summarize.py

import creepture_lab as cl
from creepture_lab.model.cpg import trace

HERE = Path(__file__).parent


def reflexes_off() -> None:
    print("| pilot, run | reflexes | on its rough ground | on unseen rough | on flat "
          "| CPG output swing, last 30 s |")
    print("|---:|---|---:|---:|---:|---|")
    for best in sorted(HERE.glob("pilots/rough[45]-*-evolved/segments-*/run-*/best.yaml")):
        saved = cl.load_genome(best)
        weights = saved.genome.weights.copy()
        kept = int(np.count_nonzero(np.diag(weights)))
        np.fill_diagonal(weights, 0)
        off = best.with_name("reflexes-off.yaml")
        off.write_text(cl.Genome(weights, saved.genome.initial_state).to_yaml(saved.config))
        rec = cl.simulate([saved.genome], saved.config, record=True)[0]
        body = np.asarray(rec.outputs)[-1800:]
        alone = trace(saved.genome, saved.config.cpg, 3600, saved.config.world.step)[-1800:]
        try:
            for what, path, out in ((f"as evolved ({kept} of {saved.genome.num})", best, body),
                                    ("switched off (no body: cpg.trace)", off, alone)):
                row = on_terrains(path)
                swing = np.ptp(out, axis=0)
                print(f"| {best.parents[2].name}, {best.parent.name[4:]} | {what} | " +
                      " | ".join(f"{v:.1f}" for v in row.values()) +
                      f" | {swing.min():.0f}-{swing.max():.0f} |")
        finally:
            off.unlink()


def fragility() -> None:
    gains = (0.0, 0.03, 0.1, 0.3)
    print("\n| rough-evolved, 4 segments | " + " | ".join(f"events k = {k}" for k in gains)
          + " |")
    print("|---|" + "---:|" * len(gains))
    for best in sorted(HERE.glob("rough/plain/segments-4/run-*/best.yaml")):
        saved = cl.load_genome(best)
        row = []
        for k in gains:
            config = saved.config.with_overrides(
                {"cpg.feedback": "contact_events" if k else "none", "cpg.feedback_gain": k})
            row.append(cl.simulate([saved.genome], config, times=(60.0,))[0].distances[60.0])
        print(f"| {best.parent.name} | " + " | ".join(f"{d:.1f}" for d in row) + " |")


def contact_changes() -> None:
    print("\n| gait | contact changes per second, per joint |")
    print("|---|---|")
    for name in ("rough/plain/segments-4/run-1", "rough/feedback/segments-4/run-1",
                 "pilots/never-stall-G/segments-2/run-1"):
        saved = cl.load_genome(HERE / name / "best.yaml")
        contacts = np.asarray(cl.simulate([saved.genome], saved.config,
                                          record=True)[0].contacts)
        rate = np.abs(np.diff(contacts, axis=0)).sum(axis=0) * 60 / (len(contacts) - 1)
        print(f"| {name} | {rate.min():.2f}-{rate.max():.2f} |")


if __name__ == "__main__":
    reflexes_off()
    fragility()
    contact_changes()
