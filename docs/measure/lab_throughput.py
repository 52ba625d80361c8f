"""The lab's throughput, as issue 23 and 26 ask it measured (not tested: a timing is a
benchmark's business). On the lab's default run (the paper's 4 segments, population 100,
20 s per evaluation) with 2 workers:

- ``serve`` with no browser against ``bench``'s 2-worker rate on the same config;
- one software-rendered Chromium tab on the Run tab against none (windows alternate, so the
  machine's drifts fall on both alike), and the playback's frames per second meanwhile;
- 20 raw WebSocket clients (tests/swarm.py) against none, and the age of their last message;
- Start to generation 1, against generation 1's own compute time, with the pool warmed at
  start-up as ``serve`` does.

After a tab closes, Chromium's GPU process goes on working for a few seconds (on the cores
the GA uses); the window after it starts once that process is idle again, and how long that
took is recorded (``chromium_busy_after_close_s``).

    python docs/measure/lab_throughput.py [--windows 3] [--seconds 8] [--out FILE.json]
"""

from __future__ import annotations

import argparse
import itertools
import json
import os
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from creepture_lab import LabConfig, run_bench
from creepture_lab.lab.server import LabServer

sys.path.insert(0, str(Path(__file__).resolve().parent))
from playing_tab_cpu import ARGS, cpu_seconds, tree

ROOT = Path(__file__).resolve().parents[2]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def wait(predicate, timeout: float, what: str) -> None:
    end = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > end:
            raise SystemExit(f"timed out waiting for {what}")
        time.sleep(0.05)


def rate(lab: LabServer, seconds: float) -> float:
    """Evaluations per second of the generations that finish within the next ``seconds``
    (each generation's own evaluations over its own time), at least two of them, after the
    one under way (it began under the previous condition)."""
    history = lab.engine.evolution.history
    first = len(history) + 1  # the generation under way started before the change
    wait(lambda: len(history) >= first, 300, "the generation under way")
    start = len(history)
    end = time.monotonic() + seconds
    wait(lambda: time.monotonic() >= end and len(history) - start >= 2, seconds + 300,
         "two generations")
    rows = history[max(start - 1, 0):]
    return statistics.median((b.evaluations - a.evaluations) / (b.wall_seconds - a.wall_seconds)
                             for a, b in itertools.pairwise(rows))


def chromium_cpu() -> float:
    """CPU seconds used so far by this process's Chromium processes."""
    def is_chromium(pid: int) -> bool:
        try:
            return "chrom" in Path(f"/proc/{pid}/cmdline").read_text()
        except OSError:
            return False
    return cpu_seconds([pid for pid in tree(os.getpid()) if is_chromium(pid)])


def chromium_settles(timeout: float = 60.0) -> float:
    """Wait until Chromium uses under 5 % of a core over half a second; return how long."""
    start = time.monotonic()
    while time.monotonic() - start < timeout:
        before, t0 = chromium_cpu(), time.monotonic()
        time.sleep(0.5)
        if (chromium_cpu() - before) / (time.monotonic() - t0) < 0.05:
            break
    return time.monotonic() - start


def start_to_first(workers: int, config: LabConfig) -> dict[str, float]:
    with tempfile.TemporaryDirectory() as out:
        lab = LabServer(config, port=free_port(), out=out, workers=workers)
        try:
            pids = lab.engine.evaluator.worker_pids  # type: ignore[attr-defined]
            wait(lambda: len(pids()) == workers, 60, "the warm pool")
            time.sleep(2)  # a user reads the page before pressing Start
            start = time.monotonic()
            lab.engine.start()
            wait(lambda: len(lab.engine.evolution.history) >= 1, 300, "generation 1")
            latency = time.monotonic() - start
            compute = lab.engine.evolution.history[0].wall_seconds
        finally:
            lab.close()
    return {"start_to_generation_1_s": latency, "generation_1_compute_s": compute,
            "start_overhead_s": latency - compute}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--windows", type=int, default=3, help="windows of each condition")
    ap.add_argument("--seconds", type=float, default=8.0, help="length of a window")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", default=str(ROOT / "docs/measure/results/lab_throughput.json"))
    args = ap.parse_args()
    config = LabConfig().with_value("ga.generations", 100_000)
    record: dict = {"config": "paper (4 segments, population 100, 20 s)",
                    "workers": args.workers}

    bench = run_bench(segments=4, population=100, workers=args.workers, repeats=3)
    record["bench_evals_per_s_n"] = bench["evals_per_s_n"]
    record.update(start_to_first(args.workers, config))

    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory() as out, sync_playwright() as p:
        lab = LabServer(config, port=free_port(), out=out, workers=args.workers)
        swarm_status = Path(out) / "swarm.json"
        try:
            lab.engine.start()
            wait(lambda: len(lab.engine.evolution.history) >= 2, 300, "two generations")
            none, tab, crowd, fps, ages, tails = [], [], [], [], [], []
            browser = p.chromium.launch(executable_path="/usr/bin/chromium", headless=True,
                                        args=ARGS)
            for _ in range(args.windows):
                none.append(rate(lab, args.seconds))
                page = browser.new_page(viewport={"width": 1500, "height": 950})
                page.goto(lab.url)
                page.get_by_text("Creepture Lab").first.wait_for(timeout=60_000)
                frames, t0 = lab.lab.playback.playback.frames_shown, time.monotonic()
                tab.append(rate(lab, args.seconds))
                fps.append((lab.lab.playback.playback.frames_shown - frames)
                           / (time.monotonic() - t0))
                page.close()
                tails.append(chromium_settles())
                none.append(rate(lab, args.seconds))
                swarm = subprocess.Popen([sys.executable, str(ROOT / "tests/swarm.py"),
                                          lab.url.replace("http", "ws"), "20",
                                          str(swarm_status)], stdin=subprocess.PIPE, text=True)
                try:
                    wait(lambda: swarm_status.exists() and
                         min(json.loads(swarm_status.read_text())["counts"] or [0]) > 5, 60,
                         "20 clients")
                    crowd.append(rate(lab, args.seconds))
                    ages.append(max(json.loads(swarm_status.read_text())["ages"]))
                finally:
                    swarm.stdin.close()  # type: ignore[union-attr]
                    swarm.wait(30)
            browser.close()
        finally:
            lab.close()
    baseline = statistics.median(none)
    record.update({
        "serve_evals_per_s_no_browser": baseline,
        "serve_over_bench": baseline / bench["evals_per_s_n"],
        "evals_per_s_one_tab": statistics.median(tab),
        "one_tab_over_none": statistics.median(tab) / baseline,
        "playback_frames_per_s_one_tab": statistics.median(fps),
        "evals_per_s_20_clients": statistics.median(crowd),
        "20_clients_over_none": statistics.median(crowd) / baseline,
        "20_clients_oldest_message_s": max(ages),
        "chromium_busy_after_close_s": tails,
        "windows": {"none": none, "one_tab": tab, "20_clients": crowd},
    })
    print(json.dumps(record, indent=2))
    Path(args.out).write_text(json.dumps(record, indent=2) + "\n")


if __name__ == "__main__":
    main()
