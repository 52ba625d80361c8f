"""Evaluators: where simulations run. In this process, in a pool of worker processes, or (see
``cluster``) on a Dask cluster; all behind one small interface, all giving identical results.

Work is cut into equal chunks, one per worker up to ``MAX_CHUNK`` genomes each, so that the
vectorised CPG, the settle passes and the per-task overhead are paid as few times as
possible. A chunk is simulated as one batch (``simulation.simulate``).

A stop (``lifecycle``) is a safe point in every wait for chunks and between the ticks of an
in-process batch: ``Stopped`` is raised there. An evaluator used as a context manager is
also closed by the stop itself, so that a wait blocked on its workers returns at once.
"""

from __future__ import annotations

import contextlib
import itertools
import logging
import math
import multiprocessing
import os
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import (
    FIRST_COMPLETED,
    CancelledError,
    Future,
    ProcessPoolExecutor,
    wait,
)
from concurrent.futures.process import BrokenProcessPool
from typing import Self

import numpy as np

from ..errors import RunError
from ..model.config import LabConfig
from ..model.fitness import INVALID_FITNESS
from ..model.genome import Genome
from ..model.simulation import Evaluation, simulate
from .lifecycle import check_stop, on_stop, parent_token, watch_parent

log = logging.getLogger(__name__)

MAX_CHUNK = 128  # genomes a batch: past this their worlds outgrow the caches
CLOSED_POLL = 0.1  # s: how often a wait for chunks checks that the evaluator is still open
MAX_RETRIES = 2  # a lone genome that kills its worker this many times is marked invalid

Progress = Callable[[int, int], None]  # (evaluations done, evaluations asked)


def chunk_slices(n: int, workers: int) -> list[slice]:
    """Split n evaluations into as few equal chunks as keep every worker busy: one per
    worker, more only past ``MAX_CHUNK`` genomes, in multiples of the worker count. A chunk's
    fixed costs (the CPG's numpy calls each tick, pymunk's settle passes) are paid once per
    chunk, and every evaluation runs the same number of ticks, so equal chunks finish
    together (docs/benchmarks.md measures the alternatives)."""
    if n <= 0:
        return []
    count = math.ceil(n / MAX_CHUNK)
    if workers > 1:
        count = workers * math.ceil(count / workers)
    count = min(count, n)
    bounds = [round(k * n / count) for k in range(count + 1)]
    return [slice(a, b) for a, b in itertools.pairwise(bounds)]


def pack(genomes: Sequence[Genome]) -> tuple[np.ndarray, np.ndarray]:
    """Genomes as two stacked arrays: compact to pickle."""
    return (np.stack([g.weights for g in genomes]), np.stack([g.initial_state for g in genomes]))


class ChunkResult(list[Evaluation]):
    """A chunk's evaluations, with which process computed them and how long it was busy."""

    pid: int = 0
    busy: float = 0.0  # s of wall time in the worker, unpacking to results


def evaluate_packed(weights: np.ndarray, states: np.ndarray, config: LabConfig,
                    times: Sequence[float] = ()) -> ChunkResult:
    """The task a worker runs: one chunk, simulated as one batch."""
    start = time.perf_counter()
    genomes = [Genome(w, s) for w, s in zip(weights, states)]
    out = ChunkResult(simulate(genomes, config, times))
    out.pid, out.busy = os.getpid(), time.perf_counter() - start
    return out


def crashed(reason: str) -> Evaluation:
    return Evaluation(fitness=INVALID_FITNESS, distance=math.nan, energy=math.nan,
                      valid=False, reason=reason)


def worker_context() -> multiprocessing.context.BaseContext:
    """forkserver (or spawn), never fork: the lab runs threads, which fork would copy badly."""
    method = "forkserver" if "forkserver" in multiprocessing.get_all_start_methods() else "spawn"
    ctx = multiprocessing.get_context(method)
    if method == "forkserver":
        ctx.set_forkserver_preload(["creepture_lab.model.simulation"])
    return ctx


def worker_pool(workers: int) -> ProcessPoolExecutor:
    """A process pool whose workers leave the terminal's signals to this process and exit
    by themselves if it dies (``lifecycle.watch_parent``)."""
    return ProcessPoolExecutor(workers, mp_context=worker_context(),
                               initializer=watch_parent, initargs=parent_token())


def stop_pool(pool: ProcessPoolExecutor, grace: float = 1.0) -> None:
    """Stop a pool now: cancel what is queued, end its workers (SIGTERM, then SIGKILL after
    ``grace`` seconds) without waiting for the chunks they run."""
    processes = list((getattr(pool, "_processes", None) or {}).values())
    # Taken before shutdown(wait=False), which forgets the manager thread.
    manager = getattr(pool, "_executor_manager_thread", None)
    pool.shutdown(wait=False, cancel_futures=True)
    for p in processes:
        with contextlib.suppress(Exception):
            p.terminate()
    end = time.monotonic() + grace
    for p in processes:
        with contextlib.suppress(Exception):
            p.join(max(0.0, end - time.monotonic()))
            if p.is_alive():
                p.kill()
                p.join(1.0)
    if manager is not None and manager is not threading.current_thread():
        _end_manager(manager, grace + 1.0)


def _end_manager(manager: threading.Thread, timeout: float) -> None:
    """Let a stopped pool's manager thread finish: it closes its wake-up pipe, and CPython's
    exit hook wakes every pool's thread without a lock, so racing a thread that is closing
    its pipe prints "OSError: Bad file descriptor" with a traceback as the process exits.
    A thread still running after ``timeout`` is taken off the hook's list (its workers are
    dead, so it ends by itself; the interpreter still joins it)."""
    with contextlib.suppress(Exception):
        manager.join(timeout)
    if manager.is_alive():
        from concurrent.futures import process
        with contextlib.suppress(Exception):
            process._threads_wakeups.pop(manager, None)


class EvaluatorClosed(RunError):
    """Evaluations were asked of an evaluator that has been closed (the run is stopping)."""

    def __init__(self, message: str = "the evaluator was closed: the run is stopping") -> None:
        super().__init__(message)


class Evaluator:
    """Evaluates genomes under a config; subclasses decide where."""

    workers = 1
    _forget_stop: Callable[[], None] | None = None

    def evaluate(self, genomes: Sequence[Genome], config: LabConfig,
                 progress: Progress | None = None) -> list[Evaluation]:
        raise NotImplementedError

    def warm(self) -> None:
        """Start whatever evaluating needs (worker processes) ahead of the first call."""

    def close(self, now: bool = False) -> None:
        """Release workers; the evaluator cannot be used afterwards. ``now``: do not wait
        for the chunks being evaluated (a stop)."""

    def __enter__(self) -> Self:
        self._forget_stop = on_stop(lambda: self.close(now=True))
        return self

    def __exit__(self, kind: type[BaseException] | None, *exc: object) -> None:
        if self._forget_stop is not None:
            self._forget_stop()
            self._forget_stop = None
        self.close(now=kind is not None)

    def describe(self) -> str:
        return f"{self.workers} worker{'s' if self.workers != 1 else ''}"


class LocalEvaluator(Evaluator):
    """Simulates in the calling process, chunk by chunk; a stop is checked between the
    ticks (``check_stop``), and ``close(now=True)`` from another thread abandons the batch
    (``EvaluatorClosed``) at its next tick."""

    _abandon = False

    def evaluate(self, genomes: Sequence[Genome], config: LabConfig,
                 progress: Progress | None = None) -> list[Evaluation]:
        self._abandon = False
        results: list[Evaluation] = []
        for part in chunk_slices(len(genomes), 1):
            results += simulate(genomes[part], config, check=self._check)
            if progress:
                progress(len(results), len(genomes))
        return results

    def _check(self) -> None:
        check_stop()
        if self._abandon:
            self._abandon = False
            raise EvaluatorClosed()

    def close(self, now: bool = False) -> None:
        """``now``: abandon the batch being evaluated (from another thread) at its next
        tick; nothing else to release, so the evaluator can be used again."""
        self._abandon = now


class ProcessEvaluator(Evaluator):
    """A pool of worker processes. A worker that dies takes only its chunk with it: the pool
    is replaced and the lost chunks run again, so results do not change."""

    task = staticmethod(evaluate_packed)  # what a worker runs on one chunk

    def __init__(self, workers: int | None = None) -> None:
        self.workers = max(1, workers or os.cpu_count() or 1)
        self._pool: ProcessPoolExecutor | None = None
        self._closed = False
        self._pool_lock = threading.Lock()  # warm() may race the first evaluate()
        self.busy: dict[int, float] = {}  # per worker pid: s busy in the last evaluate()

    def _executor(self) -> ProcessPoolExecutor:
        with self._pool_lock:
            if self._closed:
                raise EvaluatorClosed()
            if self._pool is None:
                self._pool = worker_pool(self.workers)
            return self._pool

    def warm(self) -> None:
        """Start every worker process (each answers once), so that the first generation
        costs only its evaluations. Harmless if the evaluator is closed meanwhile."""
        try:
            pool = self._executor()
            for fut in [pool.submit(os.getpid) for _ in range(self.workers)]:
                fut.result()
        except (EvaluatorClosed, BrokenProcessPool, CancelledError, RuntimeError):
            pass

    def worker_pids(self) -> list[int]:
        """Process ids of the current workers (for monitoring and fault tests)."""
        pool = self._pool
        return [] if pool is None else list(getattr(pool, "_processes", {}) or {})

    def evaluate(self, genomes: Sequence[Genome], config: LabConfig,
                 progress: Progress | None = None) -> list[Evaluation]:
        results: list[Evaluation | None] = [None] * len(genomes)
        batch = chunk_slices(len(genomes), self.workers)
        # Chunks that failed twice are split into single genomes that run alone, so a crash
        # is pinned on the genome that caused it and never on a bystander.
        suspects: list[slice] = []
        failures: dict[tuple[int, int], int] = {}
        done = 0
        succeeded, breaks = 0, 0
        self.busy = {}
        while batch or suspects:
            if not batch:
                batch = [suspects.pop(0)]
            alone = len(batch) == 1 and batch[0].stop - batch[0].start == 1
            check_stop()
            futures, retry = self._submit(batch, genomes, config)
            broke = bool(retry)
            for fut in self._completed(futures):
                part = futures[fut]
                try:
                    out = fut.result()
                except (BrokenProcessPool, CancelledError):
                    check_stop()
                    if self._closed:
                        raise EvaluatorClosed() from None
                    broke = True
                    key = (part.start, part.stop)
                    failures[key] = failures.get(key, 0) + 1
                    log.warning("a worker died while evaluating genomes %d-%d; running them "
                                "again", part.start, part.stop - 1)
                    if alone and failures[key] > MAX_RETRIES:
                        log.warning("genome %d kills its worker: marked invalid", part.start)
                        results[part] = [crashed("crashed its worker process")]
                        done += 1
                    elif alone:
                        suspects.insert(0, part)
                    elif failures[key] == 1:
                        retry.append(part)
                    else:
                        suspects += [slice(i, i + 1) for i in range(part.start, part.stop)]
                    continue
                results[part] = out
                if isinstance(out, ChunkResult):
                    self.busy[out.pid] = self.busy.get(out.pid, 0.0) + out.busy
                done += len(out)
                succeeded += len(out)
                if progress:
                    progress(done, len(genomes))
            if broke:
                self._replace_pool()
                breaks += 1
                if not succeeded and breaks > 2 * MAX_RETRIES + 2:
                    raise RunError("worker processes keep dying before finishing any work; "
                                   "try --workers 1 to see why")
            batch = retry
        return results  # type: ignore[return-value]

    def _submit(self, batch: list[slice], genomes: Sequence[Genome], config: LabConfig
                ) -> tuple[dict[Future[list[Evaluation]], slice], list[slice]]:
        """Each chunk of ``batch`` to the pool, by future; the chunks a broken pool did not
        take (to run again on a new one)."""
        pool = self._executor()
        futures: dict[Future[list[Evaluation]], slice] = {}
        for k, part in enumerate(batch):
            try:
                futures[pool.submit(self.task, *pack(genomes[part]), config)] = part
            except BrokenProcessPool:
                return futures, batch[k:]
            except RuntimeError:  # shut down under us
                if self._closed:
                    raise EvaluatorClosed() from None
                raise
        return futures, []

    def _completed(self, futures: dict[Future[list[Evaluation]], slice]
                   ) -> Iterator[Future[list[Evaluation]]]:
        """Futures as they finish; EvaluatorClosed once the evaluator is closed (a pool
        stopped under running chunks may never finish their futures, so this polls)."""
        pending = set(futures)
        while pending:
            check_stop()
            if self._closed:
                raise EvaluatorClosed()
            finished, pending = wait(pending, timeout=CLOSED_POLL, return_when=FIRST_COMPLETED)
            yield from finished

    def _replace_pool(self) -> None:
        if self._pool is not None:
            stop_pool(self._pool)
            self._pool = None

    def close(self, now: bool = False) -> None:
        self._closed = True
        pool, self._pool = self._pool, None
        if pool is None:
            return
        if now:
            stop_pool(pool)
        else:
            pool.shutdown(wait=True, cancel_futures=True)


def make_evaluator(workers: int | None = None, scheduler: str | None = None) -> Evaluator:
    """The evaluator for ``--workers N`` (1: this process) or ``--scheduler ADDRESS``."""
    if scheduler:
        from .cluster import DaskEvaluator  # optional dependency

        return DaskEvaluator(scheduler, workers)
    if workers == 1:
        return LocalEvaluator()
    return ProcessEvaluator(workers)
