"""Stopping cleanly: signals in the main process, and child processes that never outlive it.

- ``stop_on_signals()``: SIGINT, SIGTERM and SIGHUP raise ``Stopped`` in the main thread, so
  the command unwinds (dropping the generation in progress; the last complete one is on
  disk) and exits 128 + the signal's number. A second signal while it unwinds kills every
  descendant process at once and exits.
- ``watch_parent(pid)``: run in every worker, simulator and local Dask process. It ignores
  the terminal's SIGINT and SIGHUP (the main process decides when to stop) and starts a
  thread that exits the process within ``WATCH_EVERY`` seconds of the main process dying,
  however it died (SIGKILL, the OOM killer). With the forkserver start method a worker's
  parent is the forkserver, not the main process, so the main process's pid is passed in
  and watched together with its start time (a recycled pid is not the same process).
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterator
from types import FrameType

WATCH_EVERY = 0.25  # s
REDELIVER_WITHIN = 1.0  # s a stop waits at most for the main thread to leave unsafe code
SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)


class Stopped(BaseException):
    """A stop signal arrived; ``exit_code`` is 128 + its number."""

    def __init__(self, signum: int) -> None:
        super().__init__(signal.Signals(signum).name)
        self.signum = signum

    @property
    def name(self) -> str:
        return signal.Signals(self.signum).name

    @property
    def exit_code(self) -> int:
        return 128 + self.signum


_held = {"depth": 0, "pending": 0}  # critical sections open, and a signal they held back


@contextlib.contextmanager
def stop_on_signals(deadline: float | None = None,
                    last_words: Callable[[int], str] | None = None) -> Iterator[None]:
    """Within this block, the first stop signal raises ``Stopped`` in the main thread (after
    any ``signals_held`` section ends); any later one kills every descendant and exits.

    With ``deadline`` (seconds), a stop that has not finished unwinding by then (a thread
    that will not end, a slow exit) is finished by force: ``last_words(signum)`` goes to
    stderr, every descendant is killed and the process exits 128 + the signal's number.
    Safe because every run directory commit is all or nothing."""
    received: list[int] = []
    swallowed: list[int] = []  # a Stopped that a finalizer swallowed, to raise again
    insist: list[int] = []     # a re-delivery that waited long enough: raise wherever it lands

    def unsafe(frame: FrameType | None) -> bool:
        # Where a Stopped must not be raised: inside this hook (it would be lost), or in
        # multiprocessing's bookkeeping, e.g. a semaphore's finalizer between sem_unlink and
        # telling the resource tracker (which then warns of a "leaked semaphore" at exit).
        while frame is not None:
            if frame.f_code is unraisable.__code__ or frame.f_code.co_filename in _BOOKKEEPING:
                return True
            frame = frame.f_back
        return False

    def redeliver(signum: int) -> None:
        """The signal again, from another thread, once the main thread is out of there
        (or after ``REDELIVER_WITHIN`` seconds whatever it is doing: a stop is never lost)."""
        def later() -> None:
            main, end = threading.main_thread().ident, time.monotonic() + REDELIVER_WITHIN
            while unsafe(sys._current_frames().get(main or 0)):
                if time.monotonic() > end:
                    insist.append(signum)
                    break
                time.sleep(0.0005)
            # a real signal, to the main thread: it also wakes a blocking wait there
            signal.pthread_kill(main or 0, signum)

        threading.Thread(target=later, name="creepture-redeliver", daemon=True).start()

    def handler(signum: int, frame: FrameType | None) -> None:
        if insist:
            insist.pop()
        elif unsafe(frame):
            redeliver(signum)
            return
        if swallowed:  # our own re-delivery (below), not a second signal
            raise Stopped(signum)
        if received:  # asked twice: stop now, still leaving no process behind
            kill_descendants()
            os._exit(128 + signum)
        received.append(signum)
        if deadline is not None:
            _force_exit_after(deadline, signum, last_words)
        if _held["depth"]:
            _held["pending"] = signum
            return
        raise Stopped(signum)

    def unraisable(info: sys.UnraisableHookArgs) -> None:
        # A signal that lands while a finalizer runs (pymunk frees its chipmunk objects in
        # cffi gc callbacks) raises Stopped there, where Python prints it as "Exception
        # ignored" with a traceback and carries on: say nothing, and raise it again in the
        # main thread as soon as the finalizer and this hook are done.
        if isinstance(info.exc_value, Stopped):
            signum = signal.Signals(info.exc_value.signum)
            swallowed.append(signum)
            redeliver(signum)
            return
        hook(info)

    hook = sys.unraisablehook
    previous = {s: signal.signal(s, handler) for s in SIGNALS}
    sys.unraisablehook = unraisable
    try:
        yield
    finally:
        sys.unraisablehook = hook
        for s, h in previous.items():
            signal.signal(s, h)


_BOOKKEEPING = tuple(os.path.join(os.path.dirname(multiprocessing.__file__), name)
                     for name in ("synchronize.py", "util.py", "resource_tracker.py"))


def _force_exit_after(seconds: float, signum: int,
                      last_words: Callable[[int], str] | None) -> None:
    def force() -> None:
        if last_words is not None:
            with contextlib.suppress(Exception):
                os.write(2, (last_words(signum) + "\n").encode())
        kill_descendants()
        os._exit(128 + signum)

    timer = threading.Timer(seconds, force)
    timer.daemon = True  # the normal exit does not wait for it
    timer.start()


@contextlib.contextmanager
def signals_held() -> Iterator[None]:
    """Hold a stop back for a short critical section of the main thread, such as committing
    a generation: a signal that arrives meanwhile raises ``Stopped`` right after it."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    _held["depth"] += 1
    try:
        yield
    finally:
        _held["depth"] -= 1
    if not _held["depth"] and _held["pending"]:
        signum, _held["pending"] = _held["pending"], 0
        raise Stopped(signum)


def _start_time(pid: int) -> str | None:
    try:
        with open(f"/proc/{pid}/stat", "rb") as f:
            stat = f.read().decode()
    except OSError:
        return None
    return stat[stat.rindex(")") + 2:].split()[19]  # field 22: starttime


def alive(pid: int, started: str | None) -> bool:
    if started is not None:  # Linux: the same process, not a recycled pid
        return _start_time(pid) == started
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def watch_parent(pid: int, started: str | None = None) -> None:
    """Exit this process soon after process ``pid`` is gone (see the module docstring)."""
    for s in (signal.SIGINT, signal.SIGHUP):
        signal.signal(s, signal.SIG_IGN)
    started = started if started is not None else _start_time(pid)

    def watch() -> None:
        while alive(pid, started):
            time.sleep(WATCH_EVERY)
        os._exit(0)

    threading.Thread(target=watch, name="creepture-watch-parent", daemon=True).start()


def parent_token() -> tuple[int, str | None]:
    """What a child needs to watch this process: its pid and start time."""
    return os.getpid(), _start_time(os.getpid())


def descendants(pid: int | None = None) -> list[int]:
    """Every process descended from ``pid`` (default: this one), read from /proc."""
    root = os.getpid() if pid is None else pid
    children: dict[int, list[int]] = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat", "rb") as f:
                stat = f.read().decode()
        except OSError:
            continue
        ppid = int(stat[stat.rindex(")") + 2:].split()[1])
        children.setdefault(ppid, []).append(int(entry))
    out, todo = [], [root]
    while todo:
        for child in children.get(todo.pop(), []):
            out.append(child)
            todo.append(child)
    return out


def kill_descendants() -> None:
    for pid in descendants():
        with contextlib.suppress(OSError):
            os.kill(pid, signal.SIGKILL)
