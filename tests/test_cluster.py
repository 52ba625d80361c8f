"""Evaluation on a real Dask cluster on loopback: a scheduler and two workers, as separate
processes started from the command line, must give what the process pool gives."""

from __future__ import annotations

import csv
import os
import socket
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import ROOT, free_port, run_cli, wait_until

pytest.importorskip("distributed")
DASK = str(Path(sys.executable).parent / "dask")
RUN = ["--segments", "2", "--population", "30", "--elites", "8", "--generations", "6",
       "--seed", "5"]




def _listening(port: int) -> bool:
    with socket.socket() as s:
        return s.connect_ex(("127.0.0.1", port)) == 0


def _cluster(log: Path, workers: int, env: dict[str, str] | None = None):
    """A scheduler and ``workers`` one-thread workers on loopback, started as a user would
    (the workers with ``env``); yields its address."""
    port = free_port()
    procs = [subprocess.Popen([DASK, "scheduler", "--host", "127.0.0.1", "--port", str(port),
                               "--no-dashboard"], cwd=ROOT, stdout=subprocess.DEVNULL,
                              stderr=open(log / "scheduler.log", "w"))]
    address = f"tcp://127.0.0.1:{port}"
    wait_until(lambda: _listening(port), 60, 0.1, "the scheduler to listen")
    for k in range(workers):
        procs.append(subprocess.Popen(
            [DASK, "worker", address, "--nthreads", "1", "--nworkers", "1", "--no-dashboard",
             "--host", "127.0.0.1"], cwd=ROOT, stdout=subprocess.DEVNULL,
            stderr=open(log / f"worker{k}.log", "w"), env=env))
    from dask.distributed import Client

    with Client(address, timeout="30s") as client:
        client.wait_for_workers(workers, timeout=60)
    yield address
    for p in reversed(procs):
        p.terminate()
    for p in procs:
        p.wait(timeout=30)


@pytest.fixture(scope="module")
def scheduler(tmp_path_factory):
    yield from _cluster(tmp_path_factory.mktemp("dask"), 2)


def fitness_columns(out: Path) -> list[list[str]]:
    with open(out / "history.csv") as f:
        return [row[:6] for row in csv.reader(f)]


@pytest.mark.parametrize("engine", ("pymunk", pytest.param("box2d", marks=pytest.mark.slow)))
def test_evolve_on_a_dask_cluster_matches_the_process_pool(scheduler, tmp_path, engine):
    if engine == "box2d":
        pytest.importorskip("Box2D")
    pool, dask = tmp_path / "pool", tmp_path / "dask"
    a = run_cli("evolve", *RUN, "--engine", engine, "--workers", "2", "--out", pool)
    b = run_cli("evolve", *RUN, "--engine", engine, "--scheduler", scheduler, "--out", dask)
    assert a.returncode == 0, a.stderr
    assert b.returncode == 0, b.stderr
    assert "Dask at tcp://127.0.0.1" in b.stderr
    assert fitness_columns(dask) == fitness_columns(pool)
    assert (dask / "best.yaml").read_text() == (pool / "best.yaml").read_text()


def test_unreachable_scheduler_is_one_line(tmp_path):
    env = {**os.environ, "DASK_CREEPTURE__CONNECT_TIMEOUT": "3s"}  # not the default 20 s
    proc = subprocess.run([sys.executable, "-m", "creepture_lab", "evolve", *map(str, RUN),
                           "--scheduler", f"tcp://127.0.0.1:{free_port()}", "--out",
                           str(tmp_path / "x")], capture_output=True, text=True, timeout=120,
                          env=env, cwd=ROOT)
    assert proc.returncode == 2 and proc.stderr.startswith("error: cannot reach the Dask")
    assert "Traceback" not in proc.stderr


def test_a_worker_started_without_the_libm_pin_is_refused_in_one_line(tmp_path):
    from creepture_lab.model.numerics import libm_pinned
    from creepture_lab.runs.pinning import unpinned_environ

    if not libm_pinned():
        pytest.skip("no libm pin on this machine (glibc on x86-64 only)")
    env = unpinned_environ(os.environ)  # as a user starts a worker on another machine
    address = next(cluster := _cluster(tmp_path, 1, env))
    try:
        proc = run_cli("evolve", *RUN, "--scheduler", address, "--out", tmp_path / "run")
    finally:
        next(cluster, None)  # stops the cluster
    assert proc.returncode == 2, proc.stderr
    last = proc.stderr.strip().splitlines()[-1]
    assert last.startswith("error: a Dask worker on ") and \
        "GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA,-FMA4" in last, proc.stderr
    assert "Traceback" not in proc.stderr
    assert not (tmp_path / "run" / "best.yaml").exists()  # nothing CPU-picked was kept
