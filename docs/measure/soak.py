"""Issue 11's soak run: the lab with two browser tabs open for at least 1,000 generations of a
small population; the server's resident memory and evaluations per second at generation 100
and at the end.

    python docs/measure/soak.py [--generations 1000] [--out FILE.json]
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
import time

import creepture_lab as cl
from creepture_lab.lab.server import LabServer

ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]


def rss_mb() -> float:
    with open(f"/proc/{os.getpid()}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    return float("nan")


def rate(engine: cl.LabRunner, last: int = 20) -> float:
    h = engine.snapshot().history[-last - 1:]
    return (h[-1].evaluations - h[0].evaluations) / max(h[-1].wall_seconds - h[0].wall_seconds,
                                                        1e-9)


def main() -> None:
    from playwright.sync_api import sync_playwright

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--generations", type=int, default=1000)
    parser.add_argument("--out", default=None)
    args = parser.parse_args()
    config = cl.LabConfig().with_overrides({"body.segments": 2, "ga.population": 12,
                                            "ga.elites": 3, "ga.generations": args.generations})
    lab = LabServer(config, port=0, out=tempfile.mkdtemp(), workers=2)
    points = {}
    try:
        with sync_playwright() as p:
            ctx = p.chromium.launch_persistent_context(
                tempfile.mkdtemp(), executable_path="/usr/bin/chromium", headless=True,
                args=ARGS, viewport={"width": 1200, "height": 800})
            tabs = [ctx.new_page(), ctx.new_page()]
            for tab in tabs:
                tab.goto(lab.url)
            tabs[1].get_by_role("tab", name="Population", exact=True).click()
            lab.engine.start()
            t0 = time.monotonic()
            while lab.engine.status.generation < args.generations:
                g = lab.engine.status.generation
                if g >= 100 and "at_100" not in points:
                    points["at_100"] = {"generation": g, "rss_mb": rss_mb(),
                                        "evals_per_s": rate(lab.engine)}
                    print(points["at_100"], flush=True)
                if lab.engine.status.state == "paused":
                    raise SystemExit(f"the run paused: {lab.engine.status}")
                time.sleep(1.0)
            points["end"] = {"generation": lab.engine.status.generation, "rss_mb": rss_mb(),
                             "evals_per_s": rate(lab.engine),
                             "minutes": (time.monotonic() - t0) / 60}
            print(points["end"], flush=True)
            ctx.close()
    finally:
        lab.close()
    points["growth_mb"] = points["end"]["rss_mb"] - points["at_100"]["rss_mb"]
    print(json.dumps(points, indent=1))
    if args.out:
        with open(args.out, "w") as f:
            json.dump(points, f, indent=1)


if __name__ == "__main__":
    main()
