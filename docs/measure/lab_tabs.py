"""Every tab of the lab in Chromium, at the sizes a user's window has: a lab evolving the
default creature (a smaller population, so it gets somewhere in a minute), a second run under
the same --out written by ``evolve`` (so the Runs tab compares two), the playback paused at
a fixed time (the same frame every time), then one PNG per tab and size; first, before the
run starts, the tabs that wait for it, at 1500 wide. Halfway, the settings change (tau, and a
shorter fitness window, which lowers every fitness), so the Run tab marks the change, the
Runs tab lists it and the Files tab offers each stretch's best.

    python docs/measure/lab_tabs.py [--out tests/artifacts] [--prefix tab] [--generations 6]
                                    [--algorithm ga|map-elites]

writes OUT/PREFIX-<tab>-<width>.png (e.g. tab-runs-1280.png) for widths 1500 and 1280, and
OUT/PREFIX-empty-<tab>-1500.png.
"""

from __future__ import annotations

import argparse
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import creepture_lab as cl
from creepture_lab.lab.server import LabServer

CHROMIUM = "/usr/bin/chromium"
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]
SIZES = ((1500, 950), (1280, 720))
TABS = ("Run", "Settings", "Playback", "Population", "Archive", "Runs", "Files")


def wait(predicate, timeout: float, what: str):  # type: ignore[no-untyped-def]
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if value := predicate():
            return value
        time.sleep(0.1)
    raise TimeoutError(what)


def lab_with_runs(root: Path, algorithm: str = "ga") -> LabServer:
    subprocess.run([sys.executable, "-m", "creepture_lab", "evolve", "--segments", "2",
                    "--population", "16", "--elites", "4", "--generations", "3", "--seed", "4",
                    "--workers", "1", "--out", str(root / "by-evolve")], check=True,
                   capture_output=True)
    config = cl.LabConfig().with_overrides({"ga.population": 40, "ga.elites": 12,
                                            "search.algorithm": algorithm,
                                            "search.initial": 40, "search.batch": 40})
    return LabServer(config, port=0, out=root, workers=2, fps=10)


def evolve(lab: LabServer, generations: int) -> None:
    lab.engine.start()
    wait(lambda: lab.engine.status.generation >= generations // 2, 600, "generations")
    lab.engine.propose("cpg.tau", 0.7)
    lab.engine.propose("fitness.seconds", 10.0)
    wait(lambda: lab.engine.status.generation >= generations, 600, "generations")
    lab.engine.pause()
    wait(lambda: lab.engine.status.state == "paused", 120, "pause")
    runs = lab.lab.runs
    runs.refresh()
    runs.chosen.value = lab.engine.evolution.out.name  # its changes listed


def small_png(path: str) -> None:
    """256 colours, dithered (the sky's gradient bands otherwise): a third of the bytes."""
    from PIL import Image

    image = Image.open(path).convert("RGB")
    palette = image.quantize(256, method=Image.Quantize.FASTOCTREE)
    image.quantize(palette=palette, dither=Image.Dither.FLOYDSTEINBERG).save(path, optimize=True)


def shoot(browser: Any, lab: LabServer, size: tuple[int, int], tabs: tuple[str, ...],
          stem: str) -> None:
    """One screenshot per tab: STEM-<tab>-<width>.png."""
    page = browser.new_page(viewport={"width": size[0], "height": size[1]})
    page.goto(lab.url)
    page.get_by_text(re.compile(r"generation\s+\d+\s*/")).first.wait_for(timeout=60_000)
    notice = page.get_by_text("Software WebGL rendering detected").first
    try:
        notice.wait_for(timeout=10_000)
        notice.locator("xpath=ancestor::*[.//button][1]//button").first.click()
    except Exception:
        pass
    for name in tabs:
        page.get_by_role("tab", name=name, exact=True).click()
        page.wait_for_timeout(1500)  # a screenshot tool: let the page settle
        page.mouse.move(5, 5)
        path = f"{stem}-{name.lower()}-{size[0]}.png"
        page.screenshot(path=path)
        small_png(path)
        print(path, flush=True)
    page.close()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="tests/artifacts")
    parser.add_argument("--prefix", default="tab")
    parser.add_argument("--generations", type=int, default=6)
    parser.add_argument("--at", type=float, default=12.0, help="playback time shown (s)")
    parser.add_argument("--algorithm", default="ga", choices=("ga", "map-elites"),
                        help="the lab's search (map-elites: the Archive tab has a map)")
    args = parser.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    from playwright.sync_api import sync_playwright

    lab = lab_with_runs(Path(tempfile.mkdtemp()), args.algorithm)
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=ARGS)
            shoot(browser, lab, SIZES[0], ("Run", "Playback", "Population", "Runs"),
                  f"{out}/{args.prefix}-empty")
            evolve(lab, args.generations)
            pb = lab.lab.playback
            pb.refresh()
            wait(lambda: pb.playback.recording is not None, 120, "a recording")
            pb.playing.value = False
            pb.playback.playing = False
            pb.playback.seek(args.at)
            for size in SIZES:
                shoot(browser, lab, size, TABS, f"{out}/{args.prefix}")
            browser.close()
    finally:
        lab.close()


if __name__ == "__main__":
    main()
