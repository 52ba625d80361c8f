"""bench before and after portable numerics (issue 35, item 5), both engines, interleaved.

Three variants, each run as a user runs it (the command, in a fresh process):

- before: the code before portable numerics (a worktree of the commit before, given as
  --before), which evaluates with the machine's own numerics;
- native: this code with ``bench --numerics native`` (the files made before);
- portable: this code with ``bench --numerics portable`` (the default), libm pinned.

Rounds interleave the variants (the order rotates each round) so the machine's drift hits
them alike; the medians and each variant's ratio to ``before`` go to the JSON.

    python docs/measure/numerics_bench.py --before /tmp/base --rounds 5
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
OUT = ROOT / "docs" / "measure" / "results" / "numerics_bench.json"


def bench(variant: str, engine: str, before: Path, args: argparse.Namespace) -> dict:
    cmd = [sys.executable, "-m", "creepture_lab", "bench", "--engine", engine, "--json",
           "--workers", "1", "--repeats", "1", "--segments", str(args.segments),
           "--population", str(args.population), "--seconds", str(args.seconds)]
    env = {k: v for k, v in os.environ.items()
           if k not in ("GLIBC_TUNABLES", "CREEPTURE_LAB_LIBM", "PYTHONPATH")}
    if variant == "before":
        env["PYTHONPATH"] = str(before)
    else:
        cmd += ["--numerics", variant]
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=ROOT, check=True)
    return json.loads(proc.stdout.strip().splitlines()[-1])


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--before", type=Path, required=True)
    p.add_argument("--rounds", type=int, default=5)
    p.add_argument("--segments", type=int, default=4)
    p.add_argument("--population", type=int, default=100)
    p.add_argument("--seconds", type=float, default=20.0)
    args = p.parse_args()
    variants = ["before", "native", "portable"]
    samples: dict[str, dict[str, list[float]]] = {}
    for r in range(args.rounds):
        order = variants[r % 3:] + variants[:r % 3]
        for engine in ("pymunk", "box2d"):
            for v in order:
                report = bench(v, engine, args.before, args)
                key = f"{engine}/{v}"
                samples.setdefault(key, {}).setdefault("ms_per_eval", []).append(
                    report["ms_per_eval_1"])
                for phase, ms in report["breakdown_ms"].items():
                    samples[key].setdefault(phase, []).append(ms)
                print(f"round {r + 1}: {key} {report['ms_per_eval_1']:.3f} ms/eval",
                      flush=True)
    medians = {k: {m: statistics.median(x) for m, x in s.items()} for k, s in samples.items()}
    ratios = {f"{e}/{v}": medians[f"{e}/{v}"]["ms_per_eval"] / medians[f"{e}/before"][
        "ms_per_eval"] for e in ("pymunk", "box2d") for v in variants}
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps({
        "what": "ms per evaluation on 1 worker (bench --workers 1 --repeats 1), medians of "
                "interleaved rounds; ratio: to the code before portable numerics",
        "setup": vars(args) | {"before": str(args.before)}, "medians": medians,
        "ratio_to_before": ratios, "samples": samples}, indent=1, default=str))
    for k, v in ratios.items():
        print(f"{k}: {medians[k]['ms_per_eval']:.3f} ms/eval, {v:.3f} x before")


if __name__ == "__main__":
    main()
