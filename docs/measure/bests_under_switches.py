"""Issue 35's count, measured over all of them: every committed best made with portable
numerics, replayed in a subprocess under each dispatch switch (tests/test_numerics.py's
SWITCHES: OpenBLAS's kernel, glibc's libm variants, numpy's dispatch), against its stored
fitness bit for bit. The test suite replays one per kind of run under every switch but
"plain" (test_committed_bests replays all of them there); this replays all of them under
every switch (about 40 s on 2 cores for 124 bests). It reads the committed bests only (git
ls-files), so a run in progress beside it changes nothing.

    .venv/bin/python docs/measure/bests_under_switches.py   # writes its record, prints the count
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests"))

from test_numerics import SWITCHES, replay_under_switches  # noqa: E402

from creepture_lab.model.genome import SavedGenome  # noqa: E402


def main() -> None:
    # the committed ones: a run in progress beside this has a best.yaml too
    listed = subprocess.run(["git", "ls-files", "docs/results/**/best.yaml"], cwd=ROOT,
                            capture_output=True, text=True, check=True).stdout.split()
    paths = [p for p in sorted(listed) if SavedGenome.from_yaml(
        (ROOT / p).read_text()).config.world.numerics == "portable"]
    moved = replay_under_switches(paths)
    record = {"bests": len(paths), "switches": list(SWITCHES), "moved": moved,
              "moved_count": sum(len(v) for v in moved.values())}
    out = ROOT / "docs/measure/results/bests_under_switches.json"
    out.write_text(json.dumps(record, indent=1) + "\n")
    print(f"{record['moved_count']} of {len(paths)} portable bests replay differently under "
          f"any of {len(SWITCHES)} switches; {out.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
