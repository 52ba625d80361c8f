"""Evaluation on a Dask cluster (``--scheduler tcp://HOST:PORT``, or ``local`` for a
LocalCluster on this machine). Optional: ``pip install 'creepture-lab[cluster]'``.

The same chunks and the same worker task as the process pool, so the results are
bit-identical to ``--workers N``. Dask reruns a task whose worker is lost (``retries``).
The wait for chunks is a stop's safe point (``lifecycle.check_stop``), as the pool's is.

A worker this package did not start does not inherit its libm pin (docs/numerics.md): a
portable run whose own process is pinned sends each chunk with a check, and a worker started
without the pin refuses it, so that no result of a CPU-picked libm enters the run. Dask
tries the chunk again elsewhere; if it keeps landing on such workers the run stops with a
one-line error that says how to start them.
"""

from __future__ import annotations

import os
import threading
from collections.abc import Sequence
from typing import Any

from ..errors import ConfigError, RunError
from ..model.config import LabConfig
from ..model.genome import Genome
from ..model.numerics import LIBM_PIN, libm_pinned
from ..model.simulation import Evaluation
from .evaluation import (
    CLOSED_POLL,
    Evaluator,
    EvaluatorClosed,
    Progress,
    chunk_slices,
    evaluate_packed,
    pack,
)
from .lifecycle import check_stop, parent_token, watch_parent

RETRIES = 3


class UnpinnedWorker(Exception):
    """A worker whose libm is not pinned was sent a chunk that needs it."""


def evaluate_pinned(weights: Any, states: Any, config: LabConfig,
                    times: Sequence[float] = ()) -> Any:
    """``evaluate_packed``, on a worker whose libm is pinned only."""
    if not libm_pinned():
        import socket

        raise UnpinnedWorker(
            f"a Dask worker on {socket.gethostname()} (pid {os.getpid()}) was started without "
            f"the libm pin, so its results would depend on its CPU: start the workers with "
            f"GLIBC_TUNABLES={LIBM_PIN} (docs/numerics.md)")
    return evaluate_packed(weights, states, config, times)


def _watch_parent_plugin(pid: int, started: str | None) -> Any:
    """A Dask worker plugin: the worker exits by itself soon after this process dies
    (``lifecycle.watch_parent``), as the process pool's workers do."""
    from distributed import WorkerPlugin

    class WatchParent(WorkerPlugin):  # type: ignore[misc,unused-ignore]  # Dask is untyped
        def setup(self, worker: object) -> None:
            watch_parent(pid, started)

    return WatchParent()


class DaskEvaluator(Evaluator):
    def __init__(self, scheduler: str, workers: int | None = None) -> None:
        try:
            import dask.config
            from dask.distributed import Client, LocalCluster
        except ImportError:
            raise ConfigError("--scheduler needs Dask: pip install 'creepture-lab[cluster]'") \
                from None
        self._cluster = None
        self._closing = threading.Lock()  # a stop may close it from another thread
        self._closed = False
        try:
            if scheduler == "local":
                self._cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1,
                                             threads_per_worker=1, processes=True,
                                             host="127.0.0.1", dashboard_address=None)
                self._client = Client(self._cluster)
            else:
                # how long to try: Dask config (env DASK_CREEPTURE__CONNECT_TIMEOUT=5s)
                timeout = dask.config.get("creepture.connect-timeout", "20s")
                self._client = Client(scheduler, timeout=timeout)
        except (OSError, TimeoutError) as exc:
            self.close()
            raise RunError(f"cannot reach the Dask scheduler at {scheduler}: {exc}") from None
        self._scheduler = scheduler
        if self._cluster is not None:  # our own processes: they must not outlive us
            self._client.register_plugin(_watch_parent_plugin(*parent_token()),
                                         name="watch-parent")
        self.workers = max(1, sum(self._client.nthreads().values()))
        self._pinned = libm_pinned()  # then portable chunks go to pinned workers only

    def describe(self) -> str:
        return f"Dask at {self._scheduler} ({self.workers} worker threads)"

    def evaluate(self, genomes: Sequence[Genome], config: LabConfig,
                 progress: Progress | None = None) -> list[Evaluation]:
        from dask.distributed import as_completed

        self.workers = max(1, sum(self._client.nthreads().values()))  # the cluster may scale
        parts = chunk_slices(len(genomes), self.workers)
        task = evaluate_pinned if self._pinned and config.world.numerics == "portable" \
            else evaluate_packed
        futures = {self._client.submit(task, *pack(genomes[p]), config, pure=False,
                                       retries=RETRIES): p for p in parts}
        results: list[Evaluation | None] = [None] * len(genomes)
        done, finished = 0, as_completed(futures)
        while not finished.is_empty():
            check_stop()
            if self._closed:
                raise EvaluatorClosed()
            if not finished.has_ready():  # as ``as_completed`` waits, a stop looked at
                with finished.thread_condition:
                    finished.thread_condition.wait(timeout=CLOSED_POLL)
                continue
            for fut in finished.next_batch(block=False):
                part = futures[fut]
                try:
                    results[part] = fut.result()
                except UnpinnedWorker as exc:
                    raise RunError(str(exc)) from None
                done += part.stop - part.start
                if progress:
                    progress(done, len(genomes))
        return results  # type: ignore[return-value]

    def close(self, now: bool = False) -> None:
        with self._closing:
            if self._closed:
                return
            self._closed = True
        client = getattr(self, "_client", None)
        if client is not None:
            client.close()
        if self._cluster is not None:
            self._cluster.close()
