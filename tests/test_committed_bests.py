"""Every best genome committed under docs/results replays to the fitness stored with it, bit
for bit: what makes a speed-up of the engine safe to land. One per experiment folder in the
default run; all of them with ``-m slow``.

55 of the 230 replay differently on this kind of machine than on the one that made them
(docs/results/replay-machine-dependent.json says why: CPU-chosen BLAS and SIMD kernels in
the CPG); each of those must replay to the stored fitness or to what it replays to here.

Each best replays in a process of its own kind: one made with native numerics in a process
whose libm is the CPU's choice (as it was made, and as ``creepture-lab replay`` replays it),
one made with portable numerics with libm pinned."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

import pytest
from conftest import ROOT

from creepture_lab.model.genome import SavedGenome
from creepture_lab.runs.pinning import pinned_environ, unpinned_environ

RESULTS = ROOT / "docs" / "results"
BESTS = sorted(RESULTS.rglob("best.yaml"))
MACHINE_DEPENDENT = json.loads((RESULTS / "replay-machine-dependent.json").read_text())


def _folder(path: Path) -> str:
    return path.relative_to(RESULTS).parts[0]


def _one_per_folder() -> list[Path]:
    seen: dict[str, Path] = {}
    for path in BESTS:
        seen.setdefault(_folder(path), path)
    return list(seen.values())


REPLAY = """
import json, sys
from collections import defaultdict
from creepture_lab.model.genome import SavedGenome
from creepture_lab.model.simulation import simulate
by_config = defaultdict(list)
for path in json.loads(sys.stdin.read()):
    saved = SavedGenome.from_yaml(open(path).read())
    by_config[saved.config].append((path, saved))
out = []
for config, items in by_config.items():  # genomes of one config simulated as a batch
    results = simulate([s.genome for _, s in items], config)
    out += [(p, s.result["fitness"], r.fitness) for (p, s), r in zip(items, results)]
print(json.dumps(out))
"""


def _replay(paths: list[Path]) -> list[tuple[str, float, float]]:
    """(path, stored fitness, replayed fitness), each in a process of its numerics' kind."""
    kinds: dict[str, list[str]] = defaultdict(list)
    for path in paths:
        saved = SavedGenome.from_yaml(path.read_text())
        if saved.config.body.engine == "box2d":
            pytest.importorskip("Box2D")
        kinds[saved.config.world.numerics].append(str(path.relative_to(ROOT)))
    out = []
    for numerics, group in kinds.items():
        env = (pinned_environ if numerics == "portable" else unpinned_environ)(os.environ)
        proc = subprocess.run([sys.executable, "-c", REPLAY], input=json.dumps(group),
                              capture_output=True, text=True, env=env, cwd=ROOT, timeout=3000)
        assert proc.returncode == 0, proc.stderr
        out += [tuple(row) for row in json.loads(proc.stdout)]
    return out


def _wrong(rows: list[tuple[str, float, float]]) -> list[tuple[str, float, float]]:
    here = MACHINE_DEPENDENT["replayed"]
    return [(p, s, r) for p, s, r in rows if r != s and r != here.get(p)]


def test_one_best_per_experiment_folder_replays_to_its_stored_fitness():
    paths = _one_per_folder()
    assert len(paths) >= 5  # box2d-original, box2d-paper, pymunk-paper, never-stall, rough...
    rows = _replay(paths)
    assert not _wrong(rows), _wrong(rows)
    assert sum(r == s for _, s, r in rows) >= len(rows) - 2


SHARDS = 4  # quarters of the set, so that the suite's two workers stay busy to the end


@pytest.mark.slow
@pytest.mark.parametrize("shard", range(SHARDS))
def test_every_committed_best_replays_to_its_stored_fitness(shard):
    assert len(BESTS) >= 230
    mine = BESTS[shard::SHARDS]
    rows = _replay(mine)
    assert len(rows) == len(mine)
    assert not _wrong(rows), _wrong(rows)[:5]
