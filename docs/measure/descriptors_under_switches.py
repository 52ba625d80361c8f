"""Issue 35, item 1's last open row: map-elites' behaviour descriptors (model/descriptors.py:
the frequency's FFT and Hann window, the height's mean, the swing's standard deviations)
under each dispatch switch of tests/test_numerics.py, in subprocesses started as the package
starts its own (libm pinned for portable numerics). Reference genomes at 2, 4 and 5 segments,
both engines, a 20 s window; every descriptor's bits are compared with the plain run's.

    .venv/bin/python docs/measure/descriptors_under_switches.py   # writes its record
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests"))

from test_numerics import SWITCHES, _reference_sample  # noqa: E402

from creepture_lab.runs.pinning import MARK, pinned_environ  # noqa: E402

DESCRIBE = """
import json, sys
import numpy as np
from creepture_lab import Genome, LabConfig, simulate
job = json.loads(sys.stdin.read())
out = {}
for engine in ("pymunk", "box2d"):
    for segments, group in job["genomes"].items():
        config = LabConfig.from_dict({"body": {"segments": int(segments), "engine": engine},
                                      "search": {"algorithm": "map-elites"}})
        genomes = [Genome(np.array(g["weights"]), np.array(g["initial_state"])) for g in group]
        out[f"{engine}/{segments}"] = [{k: float(v).hex() for k, v in r.descriptors.items()}
                                       for r in simulate(genomes, config)]
print(json.dumps(out))
"""


def under(switch: dict[str, str], genomes: dict) -> dict:
    base = {k: v for k, v in os.environ.items() if k not in
            ("OPENBLAS_CORETYPE", "NPY_DISABLE_CPU_FEATURES", "GLIBC_TUNABLES", MARK)}
    proc = subprocess.run([sys.executable, "-c", DESCRIBE], input=json.dumps(genomes),
                          env=pinned_environ({**base, **switch}), capture_output=True,
                          text=True, cwd=ROOT, check=True)
    return json.loads(proc.stdout)


def main() -> None:
    job = {"genomes": _reference_sample(20)}
    results = {name: under(switch, job) for name, switch in SWITCHES.items()}
    plain = results["plain"]
    differ: dict[str, dict[str, int]] = {}
    for name, got in results.items():
        counts: dict[str, int] = {}
        for group, creatures in got.items():
            for mine, theirs in zip(creatures, plain[group]):
                for key in mine:
                    counts[key] = counts.get(key, 0) + (mine[key] != theirs[key])
        differ[name] = counts
    values = sum(len(c) * len(c[0]) for c in plain.values())
    record = {"creatures": sum(len(c) for c in plain.values()), "descriptor_values": values,
              "switches": {k: v for k, v in SWITCHES.items()}, "differing": differ}
    out = ROOT / "docs/measure/results/descriptors_under_switches.json"
    out.write_text(json.dumps(record, indent=1) + "\n")
    moved = sum(sum(c.values()) for c in differ.values())
    print(f"{moved} of {values} descriptor values x {len(SWITCHES) - 1} switches differ; "
          f"{out.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
