"""Stops that leave nothing behind: signals to every command, a dead parent, one writer per
run directory, full disks, hostile WebSocket messages. Processes are found by walking /proc
(the command's process group and its descendants), never by asking the pool."""

from __future__ import annotations

import errno
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from conftest import ROOT, free_port, wait_until

from creepture_lab import (
    Evolution,
    LabConfig,
    LocalEvaluator,
    RunError,
    Stopped,
    read_history,
    read_steering,
    stop_on_signals,
)
from creepture_lab.runs import rundir as rundir_module

SMALL = ["--segments", "2", "--population", "24", "--elites", "6", "--seed", "3"]
SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)


def processes_of(group: int) -> list[int]:
    """Living processes in process group ``group``, or descended from its leader."""
    parent: dict[int, int] = {}
    pgid: dict[int, int] = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            stat = Path(f"/proc/{entry}/stat").read_text()
        except OSError:
            continue
        fields = stat[stat.rindex(")") + 2:].split()
        if fields[0] == "Z":
            continue
        parent[int(entry)], pgid[int(entry)] = int(fields[1]), int(fields[2])
    found = {p for p, g in pgid.items() if g == group}
    grew = True
    while grew:
        more = {p for p, pp in parent.items() if pp in found | {group}} - found
        grew, found = bool(more), found | more
    return sorted(found)


def evolving(tmp_path: Path, out: Path, workers: int = 2, generations: int = 1):
    """``evolve`` into ``out``, once it has finished ``generations`` generations."""
    proc, err = start(tmp_path, "evolve", *SMALL, "--generations", "500", "--workers",
                      str(workers), "--out", out)
    wait_until(lambda: out.exists() and rows(out) >= generations, 60,
               what=f"{generations} generations")
    return proc, err


def start(tmp_path: Path, *args: str) -> tuple[subprocess.Popen, Path]:
    """The command in its own session (so its own process group), stderr to a file."""
    err = tmp_path / f"stderr-{time.monotonic_ns()}.txt"
    proc = subprocess.Popen([sys.executable, "-m", "creepture_lab", *map(str, args)],
                            cwd=ROOT, stdout=subprocess.DEVNULL, stderr=open(err, "w"),
                            start_new_session=True)
    return proc, err


def rows(path: Path) -> int:
    return len(read_history(path / "history.csv"))


def stop_and_check(proc: subprocess.Popen, err: Path, sig: int) -> str:
    """Send ``sig``; the command must exit 128 + sig within 5 s and leave no process."""
    assert processes_of(proc.pid), "nothing to stop"
    os.kill(proc.pid, sig)
    code = proc.wait(timeout=5)
    assert code == 128 + sig, (code, err.read_text())
    wait_until(lambda: not processes_of(proc.pid), 5, what="no process left")
    text = err.read_text()
    assert "Traceback" not in text, text
    return [line for line in text.strip().splitlines() if not tracker_noise(line)][-1]


def tracker_noise(line: str) -> bool:
    """A line of multiprocessing's resource tracker warning, at the interpreter's exit, of a
    semaphore it still had on its list though the semaphore was already unlinked ("leaked
    semaphore objects", then "No such file or directory"): seen on CI after a SIGINT to serve,
    after the stop's own last line. Not ours to print, and nothing is left on the system."""
    return "resource_tracker" in line or line.strip().startswith("warnings.warn(")


def resumable(run: Path) -> int:
    with Evolution.resume(run, LocalEvaluator()) as ev:
        assert len(ev.history) == ev.generation
        return ev.generation


@pytest.mark.parametrize("sig", SIGNALS, ids=lambda s: signal.Signals(s).name)
def test_evolve_stops_on_a_signal_and_resumes(tmp_path, sig):
    out = tmp_path / "run"
    proc, err = evolving(tmp_path, out, generations=2)
    last = stop_and_check(proc, err, sig)
    assert last.startswith(f"stopped by {signal.Signals(sig).name}; ")
    assert f"creepture-lab evolve --resume {out}" in last
    assert resumable(out) >= 2


def test_a_second_ctrl_c_stops_at_once_without_orphans(tmp_path):
    out = tmp_path / "run"
    proc, _ = evolving(tmp_path, out)
    os.kill(proc.pid, signal.SIGINT)
    os.kill(proc.pid, signal.SIGINT)
    assert proc.wait(timeout=5) == 130
    wait_until(lambda: not processes_of(proc.pid), 5, what="no process left")
    assert resumable(out) >= 1


def test_experiment_and_bench_stop_on_signals(tmp_path):
    out = tmp_path / "x"
    proc, err = start(tmp_path, "experiment", "--segments", "2", "--runs", "2",
                      "--generations", "300", "--population", "24", "--elites", "6",
                      "--workers", "2", "--out", out)
    run = out / "segments-2" / "run-1"
    wait_until(lambda: (run / "checkpoint.npz").exists() and rows(run) >= 2, 60,
               what="two generations")
    last = stop_and_check(proc, err, signal.SIGTERM)
    assert "run the same command again to resume" in last
    assert resumable(run) >= 2
    proc, err = start(tmp_path, "bench", "--segments", "2", "--population", "40",
                      "--repeats", "20", "--workers", "2")
    wait_until(lambda: "repeat 1/20" in err.read_text(), 120, 0.1,
               "the first timed repeat")  # stopped inside the timed repeats
    assert "nothing to resume" in stop_and_check(proc, err, signal.SIGHUP)


def test_a_stop_that_lands_in_a_finalizer_is_raised_after_it_with_nothing_printed(capsys):
    # as when pymunk frees a world's constraints in a cffi gc callback (seen in CI: the
    # SIGHUP to a bench printed "Exception ignored ... Traceback" and the bench went on)
    class Dropped:
        def __del__(self) -> None:
            signal.raise_signal(signal.SIGTERM)
            sum(range(1000))  # the handler runs here, inside the finalizer

    with pytest.raises(Stopped) as stop, stop_on_signals():
        Dropped()  # finalized at once
        for _ in range(1000):
            time.sleep(0.001)
    assert stop.value.signum == signal.SIGTERM
    assert "Traceback" not in capsys.readouterr().err


SEMAPHORE_FINALIZED = """
import multiprocessing, multiprocessing.synchronize as sync, os, signal, time
from creepture_lab import Stopped, stop_on_signals
unlink = sync.sem_unlink
def unlink_then_signal(name):  # the signal lands between the unlink and the tracker's word
    unlink(name)
    os.kill(os.getpid(), signal.SIGTERM)
    sum(range(1000))
sync.sem_unlink = unlink_then_signal
lock = multiprocessing.get_context("forkserver").Lock()  # registered with the tracker
try:
    with stop_on_signals():
        del lock  # its finalizer unlinks the semaphore and unregisters it
        time.sleep(1)
except Stopped:
    print("stopped", flush=True)
"""


def test_a_stop_never_cuts_a_semaphores_cleanup_in_two():
    # seen once in the suite: a SIGHUP to serve, then at its exit multiprocessing's resource
    # tracker printed "leaked semaphore objects" and "No such file or directory"
    proc = subprocess.run([sys.executable, "-c", SEMAPHORE_FINALIZED], capture_output=True,
                          text=True, timeout=60)
    assert proc.stdout == "stopped\n", proc.stderr
    assert proc.stderr == ""


def test_a_stopped_pool_leaves_nothing_for_the_exit_hook_to_race():
    # CI, once: SIGTERM to a random search, then at exit CPython's hook woke the pool's
    # manager thread while it closed its pipe ("OSError: Bad file descriptor"). stop_pool
    # meant to wait for that thread, but shutdown(wait=False) had forgotten it already.
    from concurrent.futures import process

    from creepture_lab.runs.evaluation import stop_pool, worker_pool
    for _ in range(3):
        pool = worker_pool(2)
        assert pool.submit(os.getpid).result(timeout=60) > 0
        manager = pool._executor_manager_thread
        busy = pool.submit(time.sleep, 30)  # a worker mid-chunk when the stop comes
        stop_pool(pool)
        assert busy.cancelled() or busy.done()
        assert not manager.is_alive()
        wakeup = process._threads_wakeups.get(manager)
        assert wakeup is None or wakeup._closed  # the hook skips a closed pipe


BLOCKED_IN_A_LOCK = """
import multiprocessing, sys, threading, time
from creepture_lab import stop_on_signals, stop_requested
lock = multiprocessing.get_context("forkserver").Lock()
lock.acquire()  # held for good: the main thread waits inside multiprocessing's code
def ready():  # once the main thread is waiting there
    main = threading.main_thread().ident
    while not sys._current_frames()[main].f_code.co_filename.endswith("synchronize.py"):
        time.sleep(0.001)
    print("ready", flush=True)
    while not stop_requested():
        time.sleep(0.001)
    print(f"asked by {stop_requested()}", flush=True)
threading.Thread(target=ready, daemon=True).start()
with stop_on_signals(deadline=1.0, last_words=lambda s: f"forced after signal {s}"):
    with lock:  # no safe point here, ever
        pass
"""


def test_a_stop_is_never_held_back_for_long_by_multiprocessing_code():
    # A stop no longer cares where the main thread is: it is recorded at once (the signal's
    # number reaches the stop thread through the wakeup pipe), and a main thread blocked
    # where no safe point comes (here for good, in a multiprocessing lock) is finished by
    # the deadline, as the CLI's STOP_WITHIN: the command still exits 128 + the signal's
    # number, saying why, with no traceback.
    proc = subprocess.Popen([sys.executable, "-c", BLOCKED_IN_A_LOCK], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, start_new_session=True)
    assert proc.stdout is not None and proc.stdout.readline() == "ready\n"
    os.kill(proc.pid, signal.SIGTERM)
    try:
        out, err = proc.communicate(timeout=30)
    finally:
        proc.kill()
    assert out == f"asked by {signal.SIGTERM.value}\n", err
    assert proc.returncode == 128 + signal.SIGTERM
    assert "forced after signal 15" in err and "Traceback" not in err, err


STUCK = """
import threading, time
from creepture_lab import stop_on_signals
threading.Thread(target=lambda: time.sleep(3600)).start()  # would hold the exit for good
with stop_on_signals(deadline=0.5, last_words=lambda s: f"forced after signal {s}"):
    print("ready", flush=True)
    threading.Event().wait()
"""


def test_a_stop_that_cannot_unwind_is_finished_by_force_at_the_deadline(tmp_path):
    proc = subprocess.Popen([sys.executable, "-c", STUCK], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, start_new_session=True)
    assert proc.stdout is not None and proc.stdout.readline() == "ready\n"
    os.kill(proc.pid, signal.SIGTERM)
    assert proc.wait(timeout=5) == 128 + signal.SIGTERM
    assert proc.stderr is not None and "forced after signal 15" in proc.stderr.read()


@pytest.mark.parametrize("sig", SIGNALS, ids=lambda s: signal.Signals(s).name)
def test_serve_with_a_client_and_a_run_going_stops_on_a_signal(tmp_path, sig):
    from test_lab_server import RawClient

    config = tmp_path / "small.yaml"
    config.write_text("body: {segments: 2}\nga: {population: 24, elites: 6}\n")
    port = free_port()
    out = tmp_path / "lab"
    proc, err = start(tmp_path, "serve", "--port", port, "--out", out, "--config", config,
                      "--workers", "2", "--start")
    run = out / "run-001"
    wait_until(lambda: run.exists() and rows(run) >= 1, 90, what="the lab's run")
    client = RawClient(f"http://127.0.0.1:{port}")
    try:
        wait_until(lambda: client.messages > 3, 30, what="the client's updates")
        wait_until(lambda: rows(run) >= 3, 60, what="the run going")
        last = stop_and_check(proc, err, sig)
    finally:
        client.close()
    # the command that continues this very run (tests/test_lab_tuning.py runs it)
    assert f"continue it with: creepture-lab serve --resume {run} --start --port {port}" \
        in last, err.read_text()
    assert resumable(run) >= 3


@pytest.mark.parametrize("command", ("evolve", "experiment", "bench", "serve"))
def test_sigkill_of_the_main_process_alone_leaves_no_process_within_5_s(tmp_path, command):
    out = tmp_path / "out"
    if command == "evolve":
        proc, _ = start(tmp_path, "evolve", *SMALL, "--generations", "500", "--workers",
                        "2", "--out", out)
        run = out
    elif command == "experiment":
        proc, err = start(tmp_path, "experiment", "--segments", "2", "--runs", "1",
                          "--generations", "300", "--population", "24", "--elites", "6",
                          "--workers", "2", "--out", out)
        run = out / "segments-2" / "run-1"
    elif command == "bench":
        proc, err = start(tmp_path, "bench", "--segments", "2", "--population", "40",
                          "--repeats", "20", "--workers", "2")
        wait_until(lambda: len(processes_of(proc.pid)) >= 4, 60, what="the bench's pools")
        time.sleep(2)
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=5)
        wait_until(lambda: not processes_of(proc.pid), 5, what="every child gone by itself")
        return
    else:
        config = tmp_path / "small.yaml"
        config.write_text("body: {segments: 2}\nga: {population: 24, elites: 6}\n")
        proc, err = start(tmp_path, "serve", "--port", free_port(), "--out", out, "--config",
                          config, "--workers", "2", "--start")
        run = out / "run-001"
    wait_until(lambda: run.exists() and rows(run) >= 2, 90, what="two generations")
    children = [p for p in processes_of(proc.pid) if p != proc.pid]
    assert len(children) >= 3  # the forkserver and two workers, at least
    os.kill(proc.pid, signal.SIGKILL)  # the main process only: no chance to clean up
    proc.wait(timeout=5)
    wait_until(lambda: not processes_of(proc.pid), 5, what="every child gone by itself")
    # what was checkpointed stays: a commit cut short by the kill is cut back on resume
    assert resumable(run) >= 1


def test_one_writer_per_run_directory(tmp_path):
    out = tmp_path / "run"
    proc, _ = evolving(tmp_path, out, workers=1)
    second = subprocess.run([sys.executable, "-m", "creepture_lab", "evolve", "--resume",
                             str(out)], capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert second.returncode == 2
    lines = second.stderr.strip().splitlines()
    assert len(lines) == 1 and "is being written by process" in lines[0]
    assert str(proc.pid) in lines[0] and "evolve" in lines[0]
    with pytest.raises(RunError, match="is being written by"):
        Evolution.resume(out, LocalEvaluator())
    os.kill(proc.pid, signal.SIGKILL)  # the kernel drops its lock with it
    proc.wait(timeout=10)
    wait_until(lambda: not processes_of(proc.pid), 5, what="no process left")
    with Evolution.resume(out, LocalEvaluator()) as ev:
        ev.set_config(ev.config.with_value("ga.generations", ev.generation + 1))
        ev.step()
    assert rows(out) == ev.generation


def test_the_lab_never_picks_a_run_directory_another_process_writes(tmp_path):
    from creepture_lab import LabRunner

    root = tmp_path / "lab"
    proc, _ = evolving(tmp_path, root / "run-001", workers=1)
    cfg = LabConfig().with_overrides({"body.segments": 2, "ga.population": 24,
                                      "ga.elites": 6, "ga.seed": 3})
    engine = LabRunner(cfg, LocalEvaluator(), root)
    try:
        assert engine.snapshot().run == root / "run-002" and not engine.resumed
    finally:
        engine.evolution.close()
        proc.kill()
        proc.wait()


# --- full disks ------------------------------------------------------------------------------

def small_config() -> LabConfig:
    return LabConfig().with_overrides({"body.segments": 2, "ga.population": 16,
                                       "ga.elites": 4, "ga.seed": 8, "ga.generations": 6})


def uninterrupted(tmp_path: Path) -> tuple[list, str]:
    out = tmp_path / "reference"
    with Evolution(small_config(), LocalEvaluator(), out) as ev:
        ev.run()
    return read_history(out / "history.csv"), (out / "best.yaml").read_text()


def same_fitness(a: list, b: list) -> bool:
    return [(r.generation, r.best_fitness, r.mean_fitness, r.evaluations) for r in a] == \
        [(r.generation, r.best_fitness, r.mean_fitness, r.evaluations) for r in b]


@pytest.mark.parametrize("kind", ("history.csv", "generations.bin", "best.yaml",
                                  "checkpoint.npz"))
def test_a_failed_write_keeps_the_previous_generation_whole(tmp_path, monkeypatch, kind):
    out = tmp_path / "run"
    ev = Evolution(small_config(), LocalEvaluator(), out)
    for _ in range(3):
        ev.step()
    before = {name: (out / name).read_bytes() for name in
              ("history.csv", "generations.bin", "best.yaml", "checkpoint.npz")}
    real_append, real_group = rundir_module.AppendFile.append, rundir_module.write_group

    def full(path: Path) -> OSError:
        return OSError(errno.ENOSPC, "No space left on device", str(path))

    def append(self, data):
        if self.path.name == kind:
            with open(self.path, "ab") as f:  # half a write gets to the disk first
                f.write(data[: len(data) // 2])
            raise rundir_module._oserror("write", self.path, full(self.path))
        real_append(self, data)

    def group(files):
        if any(p.name == kind for p, _ in files):
            tmp = files[0][0].parent / f".{files[0][0].name}.{os.getpid()}.tmp"
            tmp.write_bytes(b"half")
            tmp.unlink()
            raise rundir_module._oserror("write", files[0][0], full(files[0][0]))
        real_group(files)

    monkeypatch.setattr(rundir_module.AppendFile, "append", append)
    monkeypatch.setattr("creepture_lab.runs.run.write_group", group)
    with pytest.raises(RunError) as failed:
        ev.step()
    message = str(failed.value)
    assert "no space left on the device" in message and "still holds generation 3" in message
    assert "\n" not in message
    for name, data in before.items():  # nothing half-written under a final name
        assert (out / name).read_bytes() == data, name
    assert not list(out.glob(".*.tmp")) and rows(out) == 3
    monkeypatch.undo()
    ev.step()  # space again: the failed generation is saved first, then the next
    assert rows(out) == ev.generation == 5
    ev.run()
    ev.close()
    history, best = uninterrupted(tmp_path)
    assert same_fitness(read_history(out / "history.csv"), history)
    assert (out / "best.yaml").read_text() == best


def test_a_real_full_disk(tmp_path):
    """A tiny tmpfs (as root), filled until a write fails: the CLI says so in one line, the
    directory holds the last whole generation, and with room again it resumes."""
    if os.geteuid() != 0 or not shutil.which("mount"):
        pytest.skip("needs root to mount a tmpfs (the injected failures above cover it)")
    disk = tmp_path / "disk"
    disk.mkdir()
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=96k", "tmpfs", str(disk)],
                      capture_output=True).returncode != 0:
        pytest.skip("cannot mount a tmpfs here")
    try:
        out = disk / "run"
        proc = subprocess.run([sys.executable, "-m", "creepture_lab", "evolve",
                               "--segments", "2", "--population", "16", "--elites", "4",
                               "--generations", "2000", "--workers", "1", "--out", str(out)],
                              capture_output=True, text=True, cwd=ROOT, timeout=300)
        assert proc.returncode == 2, proc.stderr
        last = proc.stderr.strip().splitlines()[-1]
        assert last.startswith("error: cannot write") and "no space left" in last
        assert "Traceback" not in proc.stderr
        assert not list(out.glob(".*.tmp"))
        held = resumable(out)
        assert held >= 1 and rows(out) == held
        subprocess.run(["mount", "-o", "remount,size=8m", str(disk)], check=True)
        again = subprocess.run([sys.executable, "-m", "creepture_lab", "evolve", "--resume",
                                str(out), "--generations", str(held + 3), "--workers", "1"],
                               capture_output=True, text=True, cwd=ROOT, timeout=300)
        assert again.returncode == 0, again.stderr
        assert rows(out) == held + 3
    finally:
        subprocess.run(["umount", str(disk)], capture_output=True)


def test_the_lab_pauses_when_a_write_fails_and_goes_on_after(tmp_path, monkeypatch):
    from creepture_lab import LabRunner

    events: list[tuple[str, object]] = []
    engine = LabRunner(small_config().with_value("ga.generations", 50), LocalEvaluator(),
                       tmp_path / "lab")
    engine.subscribe(lambda e, p: events.append((e, p)))
    engine.start_thread()
    try:
        engine.step()
        wait_until(lambda: engine.status.generation == 1, 60, what="a generation")
        real = rundir_module.write_group

        def full(files):
            raise rundir_module._oserror("write", files[0][0],
                                         OSError(errno.ENOSPC, "No space left on device"))

        monkeypatch.setattr("creepture_lab.runs.run.write_group", full)
        engine.start()
        wait_until(lambda: any(e == "error" for e, _ in events), 60, what="the error")
        message = next(p for e, p in events if e == "error")
        assert "no space left on the device" in message
        wait_until(lambda: engine.status.state == "paused", 10, what="pause")
        run = engine.snapshot().run
        assert rows(run) == 1  # the disk holds generation 1, whole
        monkeypatch.setattr("creepture_lab.runs.run.write_group", real)
        engine.resume()
        wait_until(lambda: rows(run) >= 3, 60, what="saving again")
    finally:
        engine.shutdown()


# --- hostile WebSocket messages ------------------------------------------------------------

def test_malformed_messages_drop_their_connection_with_one_line_each(tmp_path, capfd):
    from test_lab_server import RawClient

    from creepture_lab.lab.server import LabServer

    lab = LabServer(small_config(), port=free_port(), out=tmp_path / "lab", workers=1)
    try:
        watcher = RawClient(lab.url)
        wait_until(lambda: watcher.messages > 0, 30, what="the watcher's first update")
        rng = np.random.default_rng(0)
        offenders = []
        for k in range(6):
            bad = RawClient(lab.url)
            offenders.append(bad)
            wait_until(lambda bad=bad: bad.messages > 0, 30, what="a connection")
            for _ in range(10):  # 60 malformed messages in all
                kind = k % 3
                try:
                    if kind == 0:
                        bad.ws.send(rng.bytes(int(rng.integers(1, 400))))
                    elif kind == 1:
                        bad.ws.send("not msgpack at all")
                    else:
                        import msgspec
                        bad.ws.send(msgspec.msgpack.encode({"type": "GuiUpdateMessage",
                                                            "uuid": 7, "updates": [1, 2]}))
                except Exception:  # dropped already: the rest go nowhere
                    break
        time.sleep(1.0)
        before = watcher.messages
        lab.engine.step()  # the lab keeps serving: a generation, and the watcher hears of it
        wait_until(lambda: lab.engine.status.generation >= 1, 60, what="a generation")
        wait_until(lambda: watcher.messages > before, 30, what="updates to the watcher")
        assert lab.hostile_log.lines <= len(offenders)
        for bad in offenders:
            bad.close()
        watcher.close()
    finally:
        lab.close()
    text = capfd.readouterr().err
    assert "Traceback" not in text, text
    assert text.count("malformed message") + text.count("could not be handled") <= 6


def test_favourites_are_recorded_and_a_resume_replays_them_exactly(tmp_path, monkeypatch):
    config = small_config().with_value("ga.generations", 6)
    with Evolution(config, LocalEvaluator(), tmp_path / "a") as a:
        for _ in range(3):
            a.step()
        a.favour([len(a.search.fitness) - 1, 5])  # the worst, and another, whatever their fitness
        a.run()
    b = Evolution(config, LocalEvaluator(), tmp_path / "b")
    for _ in range(3):
        b.step()
    b.favour([len(b.search.fitness) - 1, 5])
    real = rundir_module.write_group

    def crash(files):  # the steering line is written, generation 4 never reaches the disk
        raise rundir_module._oserror("write", files[0][0], OSError(errno.EIO, "I/O error"))

    monkeypatch.setattr("creepture_lab.runs.run.write_group", crash)
    with pytest.raises(RunError):
        b.step()
    b.close()
    monkeypatch.setattr("creepture_lab.runs.run.write_group", real)
    assert read_steering(tmp_path / "b" / "steering.jsonl") == {4: [5, 15]}
    proc = subprocess.run([sys.executable, "-m", "creepture_lab", "evolve", "--resume",
                           str(tmp_path / "b"), "--workers", "1"], capture_output=True,
                          text=True, cwd=ROOT, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert same_fitness(read_history(tmp_path / "b" / "history.csv"), a.history)
    assert (tmp_path / "b" / "best.yaml").read_text() == (tmp_path / "a" / "best.yaml").read_text()
