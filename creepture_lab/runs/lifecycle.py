"""Stopping cleanly: signals in the main process, and child processes that never outlive it.

- ``stop_on_signals()``: SIGINT, SIGTERM and SIGHUP ask for a stop. The signal handler does
  nothing in the frame it lands in (it never raises there): the interpreter's C handler
  writes the signal's number to a pipe (``signal.set_wakeup_fd``) and a thread,
  ``creepture-stop``, reads it. That thread records the stop (``stop_requested()``, with
  the signal's number), closes what was handed to ``on_stop`` (the evaluators: a
  wait blocked on workers returns at once) and keeps the deadline. The main thread raises
  ``Stopped`` at safe points only, ``check_stop()``: between generations, between the ticks
  of an in-process evaluation, in the evaluators' waits, in the workflows' loops, in
  serve's wait. A stop is never lost: the block's end raises it too, and an error that the
  closing caused (an evaluator closed under a wait) is reported as the stop. The command
  unwinds (dropping the generation in progress; the last complete one is on disk) and
  exits 128 + the signal's number.
- A second signal kills every descendant process and exits at once; the stop thread does
  it, so it works whatever the main thread is doing. With ``deadline``, a stop not
  finished by then (a thread that will not end, a main thread blocked away from any safe
  point) is finished by force the same way.
- ``signals_held()``: a short critical section of the main thread (a generation's commit)
  has no safe point inside; a stop asked meanwhile is raised right after it.
- ``watch_parent(pid)``: run in every worker, simulator and local Dask process. It ignores
  the terminal's SIGINT and SIGHUP (the main process decides when to stop) and starts a
  thread that exits the process within ``WATCH_EVERY`` seconds of the main process dying,
  however it died (SIGKILL, the OOM killer). With the forkserver start method a worker's
  parent is the forkserver, not the main process, so the main process's pid is passed in
  and watched together with its start time (a recycled pid is not the same process).
"""

from __future__ import annotations

import contextlib
import os
import select
import signal
import threading
import time
from collections.abc import Callable, Iterator
from types import FrameType

WATCH_EVERY = 0.25  # s
CLOSE_WITHIN = 10.0  # s the block's end waits for the closing a stop started (no deadline)
SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)
_END = 0  # not a signal: the block has ended, the stop thread may go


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


class _Stop:
    """The stop asked for, if any (set by the stop thread, read anywhere)."""

    def __init__(self) -> None:
        self.signum = 0  # 0: none
        self.asked = threading.Event()
        self.closed = threading.Event()  # what on_stop was given has been closed
        self.closers: list[Callable[[], None]] = []
        self.lock = threading.Lock()
        self.held = 0  # signals_held sections open in the main thread

    def reset(self) -> None:
        self.signum = 0
        self.asked.clear()
        self.closed.clear()

    def ask(self, signum: int) -> None:
        """In the stop thread: record the stop, then close everything registered."""
        self.signum = signum
        self.asked.set()
        with self.lock:
            closers = list(self.closers)

        def close() -> None:
            for closer in closers:
                with contextlib.suppress(Exception):
                    closer()
            self.closed.set()

        threading.Thread(target=close, name="creepture-close", daemon=True).start()


_stop = _Stop()


def stop_requested() -> int:
    """The number of the signal that asked for a stop, or 0."""
    return _stop.signum


def check_stop() -> None:
    """A safe point: raise ``Stopped`` if a stop was asked (in the main thread only, and
    not inside ``signals_held``, whose end raises it)."""
    if _stop.signum and not _stop.held and \
            threading.current_thread() is threading.main_thread():
        raise Stopped(_stop.signum)


def wait_for_stop(timeout: float | None = None) -> bool:
    """Block until a stop is asked (True) or ``timeout`` passes (False)."""
    return _stop.asked.wait(timeout)


def on_stop(close: Callable[[], None]) -> Callable[[], None]:
    """Have a stop call ``close()`` at once, from another thread: for what a wait may be
    blocked on, such as an evaluator's workers. Returns the call that forgets it."""
    with _stop.lock:
        _stop.closers.append(close)

    def forget() -> None:
        with _stop.lock, contextlib.suppress(ValueError):
            _stop.closers.remove(close)

    return forget


def _ignore(signum: int, frame: FrameType | None) -> None:
    """The Python-level handler: nothing (the wakeup pipe carries the signal)."""


@contextlib.contextmanager
def stop_on_signals(deadline: float | None = None,
                    last_words: Callable[[int], str] | None = None) -> Iterator[None]:
    """Within this block, the first stop signal asks for a stop (see the module
    docstring): ``Stopped`` is raised at the main thread's next safe point, or at the
    block's end; any later signal kills every descendant and exits.

    With ``deadline`` (seconds), a stop that has not finished unwinding by then (a thread
    that will not end, a slow exit) is finished by force: ``last_words(signum)`` goes to
    stderr, every descendant is killed and the process exits 128 + the signal's number.
    Safe because every run directory commit is all or nothing."""
    read, write = os.pipe()
    os.set_blocking(write, False)
    _stop.reset()
    ended = threading.Event()  # the stop thread has read the block's end
    previous = {s: signal.signal(s, _ignore) for s in SIGNALS}
    wakeup = signal.set_wakeup_fd(write, warn_on_full_buffer=False)
    threading.Thread(target=_watch, args=(read, write, ended, deadline, last_words),
                     name="creepture-stop", daemon=True).start()
    error: BaseException | None = None
    try:
        yield
    except BaseException as exc:
        error = exc
    signal.set_wakeup_fd(wakeup)
    for s, h in previous.items():
        signal.signal(s, h)
    os.write(write, bytes([_END]))
    ended.wait(1.0)  # so every signal before the block's end has been counted
    signum = _stop.signum
    if signum:
        _stop.closed.wait(deadline if deadline is not None else CLOSE_WITHIN)
    _stop.reset()
    # A stop is never lost: asked after the last safe point, it is raised here; an error
    # it caused (an evaluator closed under a wait) is reported as the stop.
    if signum and (error is None or isinstance(error, Exception)):
        raise Stopped(signum) from error
    if error is not None:
        raise error


def _watch(read: int, write: int, ended: threading.Event, deadline: float | None,
           last_words: Callable[[int], str] | None) -> None:
    """The stop thread: signal numbers from the wakeup pipe, until the block ends (and
    then until the deadline, if a stop started one)."""
    first, force_at = 0, None
    while True:
        wait = None if force_at is None else max(0.0, force_at - time.monotonic())
        if not select.select([read], [], [], wait)[0]:
            _force_exit(first, last_words)  # the deadline passed
        for signum in os.read(read, 64):
            if signum == _END:
                ended.set()
            elif signum in SIGNALS and not ended.is_set():
                if first:  # asked twice: stop now, still leaving no process behind
                    kill_descendants()
                    os._exit(128 + signum)
                first = signum
                if deadline is not None:
                    force_at = time.monotonic() + deadline
                _stop.ask(signum)
        if ended.is_set() and force_at is None:  # nothing left to enforce
            os.close(read)
            os.close(write)
            return


def _force_exit(signum: int, last_words: Callable[[int], str] | None) -> None:
    if last_words is not None:
        with contextlib.suppress(Exception):
            os.write(2, (last_words(signum) + "\n").encode())
    kill_descendants()
    os._exit(128 + signum)


@contextlib.contextmanager
def signals_held() -> Iterator[None]:
    """Hold a stop back for a short critical section of the main thread, such as committing
    a generation: a stop asked meanwhile raises ``Stopped`` right after it."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    _stop.held += 1
    try:
        yield
    finally:
        _stop.held -= 1
    check_stop()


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
