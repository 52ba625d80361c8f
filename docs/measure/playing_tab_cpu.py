"""What a playing tab costs: a lab showing a random default creature (the GA idle), one
Chromium page on the Playback tab at 1500 x 950, playback playing at the default frame rate;
the CPU seconds of that Chromium's processes (its whole process tree, nothing else's) and of
the lab's process over a window, read from /proc, and the frames the page drew.

    python docs/measure/playing_tab_cpu.py [--seconds 20] [--windows 3] [--fps 10]

At a cap the page keeps up with (the tests' 10 frames a second), the CPU is what the
rendering costs; at the default 30 a software renderer on a busy machine may take all it
gets, and the number says more about the machine than the scene.
"""

from __future__ import annotations

import argparse
import os
import re
import statistics
import tempfile
import time

import numpy as np

import creepture_lab as cl
from creepture_lab.lab.server import LabServer

CHROMIUM = "/usr/bin/chromium"
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]
TICKS = os.sysconf("SC_CLK_TCK")
# The page's animation frames: a software renderer that takes longer per frame gives fewer
# (its CPU is near a core either way: viser keeps drawing while updates arrive).
COUNT_FRAMES = ("() => { window.__frames = 0; const f = () => { window.__frames++; "
                "requestAnimationFrame(f); }; requestAnimationFrame(f); }")


def tree(root: int) -> list[int]:
    """``root`` and all its descendants."""
    children: dict[int, list[int]] = {}
    for name in os.listdir("/proc"):
        if name.isdigit():
            try:
                with open(f"/proc/{name}/stat") as f:
                    ppid = int(f.read().rsplit(")", 1)[1].split()[1])
            except OSError:
                continue
            children.setdefault(ppid, []).append(int(name))
    out, todo = [], [root]
    while todo:
        pid = todo.pop()
        out.append(pid)
        todo += children.get(pid, [])
    return out


def cpu_seconds(pids: list[int]) -> float:
    total = 0
    for pid in pids:
        try:
            with open(f"/proc/{pid}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
            total += int(fields[11]) + int(fields[12])  # utime + stime
        except OSError:
            continue
    return total / TICKS


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=20.0)
    parser.add_argument("--windows", type=int, default=3)
    parser.add_argument("--fps", type=float, default=10.0)
    args = parser.parse_args()
    from playwright.sync_api import sync_playwright

    lab = LabServer(cl.LabConfig(), port=0, out=tempfile.mkdtemp(), workers=1, fps=args.fps)
    try:
        genome = cl.Genome.random(cl.LabConfig().body.segments, np.random.default_rng(3))
        pb = lab.lab.playback
        pb.show_genome(genome, cl.LabConfig(), "random")
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=ARGS)
            page = browser.new_page(viewport={"width": 1500, "height": 950})
            page.goto(lab.url)
            page.get_by_text(re.compile(r"generation\s+\d+\s*/")).first.wait_for(
                timeout=60_000)
            page.get_by_role("tab", name="Playback", exact=True).click()
            end = time.monotonic() + 60
            while pb.playback.recording is None and time.monotonic() < end:
                time.sleep(0.2)
            time.sleep(5)  # past the first frames' shader compiles
            # the driver's children: this browser only, not another one on the machine
            pids = [q for q in tree(os.getpid()) if q != os.getpid()]
            page.evaluate(COUNT_FRAMES)
            rates, lab_rates, drawn = [], [], []
            for _ in range(args.windows):
                before, mine, t0 = cpu_seconds(pids), time.process_time(), time.monotonic()
                frames = page.evaluate("window.__frames")
                time.sleep(args.seconds)
                wall = time.monotonic() - t0
                drawn.append((page.evaluate("window.__frames") - frames) / wall)
                rates.append((cpu_seconds(pids) - before) / wall)
                lab_rates.append((time.process_time() - mine) / wall)
                print(f"chromium {rates[-1]:.2f} cores, {drawn[-1]:.1f} page frames/s, lab "
                      f"process {lab_rates[-1]:.2f} cores, {pb.playback.fps:g} fps cap",
                      flush=True)
            print(f"median: chromium {statistics.median(rates):.2f} cores, "
                  f"{statistics.median(drawn):.1f} page frames/s, "
                  f"lab {statistics.median(lab_rates):.2f} cores")
            browser.close()
    finally:
        lab.close()


if __name__ == "__main__":
    main()
