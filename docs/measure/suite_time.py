"""How long a newcomer waits for the suite (issue 26): the README's test command, install
included, on fresh clones of this repository, one after another. Each run's wall time, its
pytest summary and its ten slowest tests go to the JSON file.

    python docs/measure/suite_time.py [--runs 3] [--out docs/measure/results/suite_time.json]

The command is read from the README (its second fenced block), so what is timed is what a
reader is told to run. Needs git, and Chromium at /usr/bin/chromium for the browser tests.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import re
import subprocess
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def readme_test_command() -> str:
    blocks = re.findall(r"```\n(.*?)\n```", (ROOT / "README.md").read_text(), re.S)
    return blocks[1].strip()


def one_run(command: str) -> dict[str, object]:
    with tempfile.TemporaryDirectory() as tmp:
        clone = Path(tmp) / "creepture-lab"
        subprocess.run(["git", "clone", "-q", str(ROOT), str(clone)], check=True)
        # empty download caches, as on a fresh machine
        env = {**os.environ, "XDG_CACHE_HOME": str(Path(tmp) / "cache")}
        start = time.monotonic()
        proc = subprocess.run(["bash", "-c", command], cwd=clone, capture_output=True, text=True,
                              env=env)
        wall = time.monotonic() - start
    out = proc.stdout.splitlines()
    summary = next((line.strip("= ") for line in reversed(out) if " in " in line and
                    ("passed" in line or "failed" in line)), "")
    slowest = [line for line in out if re.match(r"^\d+\.\d+s (setup|call|teardown) ", line)]
    failed = [line for line in out if line.startswith(("FAILED ", "ERROR "))]
    return {"wall_seconds": round(wall, 1), "returncode": proc.returncode,
            "summary": summary, "failed": failed, "slowest": slowest[:10]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--out", type=Path, default=ROOT / "docs/measure/results/suite_time.json")
    args = parser.parse_args()
    command = readme_test_command()
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT,
                            capture_output=True, text=True).stdout.strip()
    runs = []
    for k in range(args.runs):
        runs.append(one_run(command))
        print(f"run {k + 1}: {runs[-1]['wall_seconds']} s, {runs[-1]['summary']}", flush=True)
    args.out.write_text(json.dumps({"command": command, "commit": commit,
                                    "machine": f"{platform.machine()}, {os.cpu_count()} cores",
                                    "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
                                    "runs": runs}, indent=2) + "\n")


if __name__ == "__main__":
    main()
