"""Every example in examples/, run as a user would, at its default size; each asserts
something about its output."""

from __future__ import annotations

import re
import subprocess
import sys

import pytest
from conftest import ROOT

from creepture_lab import load_genome, read_history


def run_example(name: str, *args: str) -> str:
    proc = subprocess.run([sys.executable, str(ROOT / "examples" / name), *args],
                          capture_output=True, text=True, cwd=ROOT, timeout=180)
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr
    return proc.stdout


def test_evolve_and_plot(tmp_path):
    out = tmp_path / "run"
    text = run_example("evolve_and_plot.py", "--out", str(out))
    assert (out / "fitness.png").stat().st_size > 10_000
    rows = read_history(out / "history.csv")
    assert len(rows) == 15 and text.count("generation ") == 15
    best, random = map(float, re.search(r"best fitness (\S+) \(a random genome: (\S+)\)",
                                        text).groups())
    assert best == pytest.approx(max(r.best_fitness for r in rows), abs=0.01)
    assert best > random + 10


def test_two_engines(tmp_path):
    pytest.importorskip("Box2D")
    png = tmp_path / "paths.png"
    text = run_example("two_engines.py", "--out", str(png))
    assert png.stat().st_size > 10_000
    distances = dict(re.findall(r"^(\w+): distance (\S+) at", text, re.M))
    assert set(distances) == {"pymunk", "box2d"}
    assert float(distances["box2d"]) > 30  # the gait crawls on its own engine


def test_custom_fitness(tmp_path):
    out = tmp_path / "run"
    text = run_example("custom_fitness.py", "--out", str(out))
    best, again, random = map(float, re.search(
        r"best com_speed (\S+) \(replayed: (\S+); a random genome: (\S+)\)", text).groups())
    assert best == again and best > random
    saved = load_genome(out / "best.yaml")
    assert saved.config.fitness.measure == "com_speed"
    assert saved.config.fitness.plugin == "custom_fitness"


@pytest.mark.slow  # a LocalCluster of its own; test_cluster.py covers Dask in the default run
def test_dask_local():
    pytest.importorskip("dask.distributed")
    text = run_example("dask_local.py")
    assert "bit-identical on Dask and in the process pool" in text
