"""Faults inflicted on purpose: SIGKILL of a run at awkward moments, dead workers, a genome
that kills its worker every time."""

from __future__ import annotations

import csv
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from conftest import ROOT

from creepture_lab.model.config import LabConfig
from creepture_lab.model.genome import Genome
from creepture_lab.runs.evaluation import LocalEvaluator, ProcessEvaluator, evaluate_packed

RUN = ["--segments", "2", "--population", "40", "--elites", "8", "--generations", "7",
       "--seed", "11", "--workers", "2"]


def fitness_columns(out: Path) -> list[list[str]]:
    with open(out / "history.csv") as f:
        return [row[:6] for row in csv.reader(f)]


def start(args, wrapper: str | None = None) -> subprocess.Popen:
    code = wrapper or "from creepture_lab.cli.main import main; raise SystemExit(main())"
    return subprocess.Popen([sys.executable, "-c", code, *map(str, args)], cwd=ROOT,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)


def kill_all(proc: subprocess.Popen) -> None:
    """SIGKILL the run and its workers, as a crash or the OOM killer would."""
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait(timeout=30)


def wait_for(predicate, timeout=120.0, every=0.005):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return
        time.sleep(every)
    raise AssertionError("timed out")


def mtime(path: Path) -> float:
    try:
        return path.stat().st_mtime_ns
    except FileNotFoundError:
        return 0


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    out = tmp_path_factory.mktemp("ref") / "run"
    proc = start(["evolve", *RUN, "--out", out])
    assert proc.wait(timeout=300) == 0, proc.stderr.read()
    return fitness_columns(out), (out / "best.yaml").read_text()


def resume_and_compare(out: Path, reference) -> None:
    proc = start(["evolve", "--resume", out, "--workers", "2"])
    assert proc.wait(timeout=300) == 0, proc.stderr.read()
    assert fitness_columns(out) == reference[0]
    assert (out / "best.yaml").read_text() == reference[1]
    assert not list(out.glob(".*.tmp"))


def checkpoints_seen(out: Path, count: int) -> None:
    """Wait until checkpoint.npz has been (re)written ``count`` times."""
    seen, last = 0, 0
    while seen < count:
        wait_for(lambda: mtime(out / "checkpoint.npz") != last, every=0.0005)
        last, seen = mtime(out / "checkpoint.npz"), seen + 1


def test_sigkill_mid_generation_then_resume(tmp_path, reference):
    out = tmp_path / "run"
    proc = start(["evolve", *RUN, "--out", out])
    checkpoints_seen(out, 2)
    before = mtime(out / "checkpoint.npz")
    time.sleep(0.04)  # inside the next generation's evaluations (about 0.2 s each)
    assert mtime(out / "checkpoint.npz") == before
    kill_all(proc)
    assert len(fitness_columns(out)) == 1 + 2
    resume_and_compare(out, reference)


def test_sigkill_right_after_a_checkpoint_then_resume(tmp_path, reference):
    out = tmp_path / "run"
    proc = start(["evolve", *RUN, "--out", out])
    checkpoints_seen(out, 3)
    kill_all(proc)
    resume_and_compare(out, reference)


KILL_DURING_CHECKPOINT = """
import os, signal, sys
import creepture_lab.runs.run as run
real = run.write_group
count = {"n": 0}
def torn(files):
    for path, data in files:
        if str(path).endswith("checkpoint.npz"):
            count["n"] += 1
            if count["n"] == 4:  # the 4th generation's commit: checkpoint half written, death
                tmp = os.path.join(os.path.dirname(path), ".checkpoint.npz.torn.tmp")
                with open(tmp, "wb") as f:
                    f.write(data[: len(data) // 2])
                    f.flush()
                    os.fsync(f.fileno())
                os.killpg(os.getpgid(0), signal.SIGKILL)
    real(files)
run.write_group = torn
from creepture_lab.cli.main import main
raise SystemExit(main())
"""


def test_sigkill_during_the_checkpoint_write_then_resume(tmp_path, reference):
    out = tmp_path / "run"
    proc = start(["evolve", *RUN, "--out", out], wrapper=KILL_DURING_CHECKPOINT)
    assert proc.wait(timeout=300) == -signal.SIGKILL
    assert (out / ".checkpoint.npz.torn.tmp").exists()
    assert len(fitness_columns(out)) == 1 + 4  # history was written, the checkpoint was not
    resume_and_compare(out, reference)


def test_resume_refuses_another_config(tmp_path, reference):
    out = tmp_path / "run"
    proc = start(["evolve", *RUN, "--generations", "2", "--out", out])
    assert proc.wait(timeout=300) == 0
    (out / "config.yaml").write_text((out / "config.yaml").read_text().replace("beta: 5.5",
                                                                              "beta: 4.5"))
    proc = start(["evolve", "--resume", out])
    assert proc.wait(timeout=60) == 2
    assert "differs from the config its checkpoint was written under" in proc.stderr.read()


def descendants(pid: int) -> list[int]:
    children: dict[int, list[int]] = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                ppid = int((entry / "stat").read_text().rsplit(")", 1)[1].split()[1])
            except (OSError, IndexError):
                continue
            children.setdefault(ppid, []).append(int(entry.name))
    out, todo = [], [pid]
    while todo:
        for c in children.get(todo.pop(), []):
            out.append(c)
            todo.append(c)
    return out


def test_killing_a_worker_mid_generation_changes_nothing(tmp_path, reference):
    out = tmp_path / "run"
    proc = start(["evolve", *RUN, "--out", out])
    checkpoints_seen(out, 2)
    time.sleep(0.03)
    # evolve -> forkserver -> workers: kill one worker (a grandchild), nothing else.
    grandchildren = [p for p in descendants(proc.pid) if int(Path(f"/proc/{p}/stat")
                     .read_text().rsplit(")", 1)[1].split()[1]) != proc.pid]
    assert grandchildren, "no worker process found"
    os.kill(grandchildren[0], signal.SIGKILL)
    assert proc.wait(timeout=300) == 0
    assert "a worker died" in proc.stderr.read()
    assert fitness_columns(out) == reference[0]
    assert (out / "best.yaml").read_text() == reference[1]


CFG = LabConfig().with_overrides({"body.segments": 2, "fitness.seconds": 5.0})


def genomes(n, seed=0):
    rng = np.random.default_rng(seed)
    return [Genome.random(2, rng) for _ in range(n)]


def test_evaluator_replaces_a_killed_worker_with_identical_results():
    pool = genomes(80)
    expected = [r.fitness for r in LocalEvaluator().evaluate(pool, CFG)]
    with ProcessEvaluator(2) as ev:
        ev.evaluate(pool[:4], CFG)
        victim = ev.worker_pids()[0]
        timer = threading.Timer(0.05, os.kill, (victim, signal.SIGKILL))
        timer.start()
        got = [r.fitness for r in ev.evaluate(pool, CFG)]
        timer.join()
        assert victim not in ev.worker_pids()
    assert got == expected


def poisoned(weights, states, config, times=()):
    """A worker task that dies on any genome whose weights are all 1 (a 'physics crash')."""
    if any((w == 1).all() for w in weights):
        os._exit(3)
    return evaluate_packed(weights, states, config, times)


class PoisonedEvaluator(ProcessEvaluator):
    task = staticmethod(poisoned)


def test_a_genome_that_always_kills_its_worker_is_marked_invalid():
    pool = genomes(20, seed=4)
    pool[13] = Genome(np.ones((4, 4), dtype=int), pool[13].initial_state)
    expected = LocalEvaluator().evaluate(pool, CFG)
    with PoisonedEvaluator(2) as ev:
        got = ev.evaluate(pool, CFG)
    assert not got[13].valid and got[13].fitness == -np.inf
    assert "crashed its worker" in got[13].reason
    assert [r.fitness for i, r in enumerate(got) if i != 13] == \
        [r.fitness for i, r in enumerate(expected) if i != 13]
