"""Shared helpers: run the CLI as a user would, in a subprocess."""

from __future__ import annotations

import os
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def pytest_configure(config):
    """Run the tests with libm pinned, as the ``creepture-lab`` command runs new work
    (runs/pinning.py): a result computed here then equals one from a CLI subprocess. The
    test process starts itself again (capture is suspended here, so its output stays on
    the terminal); xdist's workers inherit the environment."""
    from creepture_lab.model.numerics import libm_pinned
    from creepture_lab.runs.pinning import can_pin, restart_pinned_for

    if os.environ.get("CREEPTURE_ALL_TESTS") == "1" and config.option.markexpr == "not slow":
        config.option.markexpr = ""  # CI: the slow tests too, in the same session (.ci/run)
    if not can_pin() or libm_pinned():
        return
    capture = config.pluginmanager.getplugin("capturemanager")
    if capture is not None:
        capture.stop_global_capturing()
    restart_pinned_for("portable")


def run_cli(*args: str, timeout: float = 300, input: str | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "creepture_lab", *map(str, args)],
                          capture_output=True, text=True, timeout=timeout, input=input, cwd=ROOT)


def main_cli(*args: str) -> subprocess.CompletedProcess[str]:
    """The CLI's ``main`` in this process, as ``run_cli`` reports it: for the many bad-input
    checks, which need no process of their own (a Python and its imports cost more than the
    check). What a user sees from a real process is checked by run_cli's tests."""
    import contextlib
    import io

    from creepture_lab.cli.main import main

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main([str(a) for a in args])
        except SystemExit as exit:  # argparse's own errors
            code = exit.code if isinstance(exit.code, int) else 2
    return subprocess.CompletedProcess(["creepture-lab", *map(str, args)], code,
                                       out.getvalue(), err.getvalue())


def assert_clean_error(proc: subprocess.CompletedProcess[str], *fragments: str) -> None:
    """Exit 2, one line on stderr starting 'error:', no traceback, mentioning each fragment."""
    assert proc.returncode == 2, (proc.returncode, proc.stdout, proc.stderr)
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), proc.stderr
    assert "Traceback" not in proc.stderr
    for f in fragments:
        assert f in lines[0], (f, lines[0])


@pytest.fixture
def cli():
    return run_cli


def wait_until(predicate, timeout: float = 60.0, every: float = 0.05, what: str = "condition"):
    """Poll ``predicate`` until it returns something true (returned), or fail."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        value = predicate()
        if value:
            return value
        time.sleep(every)
    raise AssertionError(f"timed out waiting for {what}")


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


# The modules that take longest (pytest --durations, 2 cores), started right after the
# browser group so that no long one is left for the end while the other process idles.
LONGEST = ("test_stops", "test_faults", "test_examples", "test_experiment", "test_engine_cli",
           "test_hostile_input", "test_cluster", "test_render", "test_lab_server")


def pytest_collection_modifyitems(config, items):
    """Under pytest-xdist (``--dist loadgroup``), a module's tests stay in one process (they
    share module fixtures), and the browser modules share one: each runs a lab and a
    software-rendered Chromium, and two of them at once on two cores starve each other.
    A test's shards (a ``shard`` parameter) are groups of their own.
    The browser group and the committed bests' shards, the longest, go first (pyproject's
    addopts turn off xdist's reordering by test count), then the longest modules, then the
    rest as collected."""
    def group(item):
        if item.get_closest_marker("browser"):
            return "browser"
        shard = getattr(item, "callspec", None) and item.callspec.params.get("shard")
        # a test split into shards (test_committed_bests) runs on every worker at once
        return item.module.__name__ + ("" if shard is None else f"[{shard}]")

    for item in items:
        item.add_marker(pytest.mark.xdist_group(group(item)))

    def rank(item):
        g = group(item)
        if g == "browser":
            return 0
        if g.startswith("test_committed_bests["):  # -m slow's shards, the next longest
            return 0.5
        return 1 + LONGEST.index(g) if g in LONGEST else 99

    items.sort(key=rank)  # stable: each module keeps its own order
