"""The lab's engine: a GA run in a background thread, steered by commands, watched by events.

The UI never touches the run: it calls the command methods (thread-safe, they only queue),
proposes settings (validated at once, applied by the engine thread at the start of the next
generation), and subscribes to events. Evaluations go to worker processes, so this thread
mostly waits and the server stays responsive.

Runs live in numbered directories under ``out`` (``run-001``, ``run-002``, ...): Reset
starts the next one, so no earlier run's files are overwritten.
"""

from __future__ import annotations

import logging
import queue
import re
import threading
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from .config import LabConfig, field_info
from .errors import CreeptureError
from .evaluation import Evaluator
from .run import Evolution

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Status:
    """What the page shows about the run, at one moment."""

    state: str = "idle"              # idle | running | paused | finished
    run: str = ""                    # run directory
    generation: int = 0
    generations: int = 0
    best_fitness: float | None = None
    best_distance: float | None = None
    evals_per_s: float = 0.0
    eta_seconds: float | None = None
    done: int = 0                    # evaluations finished in the current generation
    asked: int = 0                   # evaluations in the current generation
    pending: dict[str, Any] = field(default_factory=dict)  # settings waiting for Reset


Listener = Callable[[str, Any], None]  # (event, payload)


class LabEngine:
    """Events: ``status`` (Status), ``generation`` (GenerationStats), ``best``
    (Genome, LabConfig), ``config`` (LabConfig applied), ``reset`` (run directory),
    ``error`` (message)."""

    def __init__(self, config: LabConfig, evaluator: Evaluator, out: str | Path) -> None:
        self.evaluator = evaluator
        self.root = Path(out)
        self._lock = threading.RLock()
        self._listeners: list[Listener] = []
        self._commands: queue.Queue[tuple[str, Any]] = queue.Queue()
        self._config = config        # the config the next generation will use
        self._reset_pending: dict[str, Any] = {}
        self._status = Status()
        self._running = False
        self._steps = 0              # generations to run before pausing (Step)
        self._stop = threading.Event()
        self.resumed = False
        # (time, key, value) of the latest proposals: when the server saw each change.
        self.received: deque[tuple[float, str, Any]] = deque(maxlen=1000)
        self.evolution = self._open_run(config, resume=True)
        self._thread = threading.Thread(target=self._loop, name="creepture-engine", daemon=True)

    # --- lifecycle ---------------------------------------------------------------------
    def start_thread(self) -> None:
        self._thread.start()
        self._publish_status()

    def shutdown(self) -> None:
        self._stop.set()
        self._commands.put(("stop", None))
        if self._thread.is_alive():
            self._thread.join(timeout=60)
        self.evaluator.close()

    def subscribe(self, listener: Listener) -> None:
        self._listeners.append(listener)

    # --- commands (any thread) ---------------------------------------------------------
    def start(self) -> None:
        self._commands.put(("run", None))

    def pause(self) -> None:
        self._commands.put(("pause", None))

    def resume(self) -> None:
        self._commands.put(("run", None))

    def step(self) -> None:
        self._commands.put(("step", None))

    def reset(self, seed: int | None = None) -> None:
        self._commands.put(("reset", seed))

    def propose(self, key: str, value: Any) -> LabConfig:
        """Validate one setting now; the engine applies it from the next generation (or at
        Reset, for settings that change the genome). Raises ConfigError if invalid."""
        self.received.append((time.time(), key, value))
        with self._lock:
            candidate = self._config.with_value(key, value)
            if field_info(key)["reset"]:
                section, name = key.split(".")
                self._reset_pending[key] = getattr(getattr(candidate, section), name)
                self._publish_status()  # show "pending until Reset" at once
            else:
                self._config = candidate
        self._commands.put(("config", None))
        return candidate

    def load_config(self, config: LabConfig) -> None:
        """Take a whole config (an upload): GA and evaluation settings from the next
        generation; segments and seed at the next Reset."""
        with self._lock:
            current = self.evolution.config
            for key in ("body.segments", "ga.seed"):
                section, name = key.split(".")
                if getattr(getattr(config, section), name) != \
                        getattr(getattr(current, section), name):
                    self._reset_pending[key] = getattr(getattr(config, section), name)
            self._config = config.with_overrides({"body.segments": current.body.segments,
                                                  "ga.seed": current.ga.seed})
        self._commands.put(("config", None))

    # --- queries (any thread) ----------------------------------------------------------
    @property
    def status(self) -> Status:
        return self._status

    @property
    def config(self) -> LabConfig:
        """The config the next generation will use (pending Reset settings not included)."""
        return self._config

    def pending_config(self) -> LabConfig:
        with self._lock:
            return self._config.with_overrides(self._reset_pending) if self._reset_pending \
                else self._config

    def snapshot(self) -> dict[str, Any]:
        """History, best genome and the config of the current run, consistently."""
        with self._lock:
            ev = self.evolution
            return {"history": list(ev.history), "config": ev.config, "run": ev.out,
                    "best": None if ev.best is None else (ev.best.genome, ev.best_config)}

    def best_yaml(self) -> str | None:
        """The best genome file of the current run (serialised only when asked for)."""
        with self._lock:
            return self.evolution.best_yaml()

    # --- the engine thread -------------------------------------------------------------
    def _loop(self) -> None:
        while not self._stop.is_set():
            try:
                block = not (self._running or self._steps)
                cmd, arg = self._commands.get(block=block, timeout=None if block else 0)
            except queue.Empty:
                cmd, arg = "", None
            try:
                if cmd == "stop":
                    break
                self._handle(cmd, arg)
                if (self._running or self._steps) and self._commands.empty():
                    self._generation()
            except CreeptureError as exc:
                self._running, self._steps = False, 0
                self._emit("error", str(exc))
                self._publish_status()
            except Exception as exc:  # keep the lab alive; the run directory is intact
                log.exception("engine error")
                self._running, self._steps = False, 0
                self._emit("error", f"internal error: {exc}")
                self._publish_status()

    def _handle(self, cmd: str, arg: Any) -> None:
        if cmd == "run":
            self._running = not self.evolution.finished
        elif cmd == "pause":
            self._running, self._steps = False, 0
        elif cmd == "step":
            self._steps += 1
        elif cmd == "config":
            self._apply_config()
        elif cmd == "reset":
            self._do_reset(arg)
        if cmd:
            self._publish_status()

    def _apply_config(self) -> None:
        with self._lock:
            config = self._config
            changed = config != self.evolution.config
            if changed:
                self.evolution.set_config(config)
        if changed:
            self._emit("config", config)

    def _do_reset(self, seed: int | None) -> None:
        with self._lock:
            overrides = dict(self._reset_pending)
            if seed is not None:
                overrides["ga.seed"] = seed
            config = self._config.with_overrides(overrides) if overrides else self._config
            self._reset_pending.clear()
            self._config = config
            self.evolution = self._open_run(config)
            self._running, self._steps = False, 0
        self._emit("reset", self.evolution.out)
        self._emit("config", config)

    def _generation(self) -> None:
        self._apply_config()
        ev = self.evolution
        if ev.finished:
            self._running, self._steps = False, 0
            return
        started = time.perf_counter()
        asked = len(ev.ga.ask())

        def progress(done: int, total: int) -> None:
            rate = done / max(time.perf_counter() - started, 1e-6)
            self._status = replace(self._status, done=done, asked=total, evals_per_s=rate)
            self._emit("status", self._status)

        self._status = replace(self._status, done=0, asked=asked)
        previous_best = ev.best
        stats = ev.step(progress)  # unlocked: queries stay instant while it runs
        elapsed = time.perf_counter() - started
        if self._steps:
            self._steps -= 1
        if ev.finished:
            self._running = False
        self._emit("generation", stats)
        if ev.best is not None and ev.best is not previous_best:
            self._emit("best", (ev.best.genome, ev.best_config))
        self._publish_status(rate=asked / max(elapsed, 1e-6), seconds=elapsed)

    # --- helpers -----------------------------------------------------------------------
    def _open_run(self, config: LabConfig, resume: bool = False) -> Evolution:
        """A new numbered run; with ``resume``, continue the newest one if it was made under
        this same config (another config starts a new run beside it: nothing is mixed)."""
        self.root.mkdir(parents=True, exist_ok=True)
        numbers = [int(m.group(1)) for p in self.root.iterdir()
                   if (m := re.fullmatch(r"run-(\d{3,})", p.name))]
        latest = self.root / f"run-{max(numbers):03d}" if numbers else None
        if latest is not None and resume:
            try:
                ev = Evolution.resume(latest, self.evaluator)
                if ev.config.evaluation_key() == config.evaluation_key() and \
                        ev.config.body.segments == config.body.segments:
                    self._config = ev.config
                    self.resumed = True
                    return ev
                log.warning("%s was made under another config: starting a new run", latest)
            except CreeptureError as exc:
                log.warning("not resuming %s: %s", latest, exc)
        path = self.root / f"run-{(max(numbers) + 1 if numbers else 1):03d}"
        return Evolution(config, self.evaluator, path)

    def _publish_status(self, rate: float | None = None, seconds: float | None = None) -> None:
        ev = self.evolution
        best = ev.best
        state = "finished" if ev.finished else ("running" if self._running or self._steps
                                                else ("paused" if ev.generation else "idle"))
        rate = self._status.evals_per_s if rate is None else rate
        left = ev.config.ga.generations - ev.generation
        eta = None if seconds is None or state != "running" else left * seconds
        self._status = Status(
            state=state, run=str(ev.out), generation=ev.generation,
            generations=ev.config.ga.generations,
            best_fitness=None if best is None else best.fitness,
            best_distance=None if best is None else best.extra.distance,
            evals_per_s=rate, eta_seconds=eta, done=self._status.done,
            asked=self._status.asked, pending=dict(self._reset_pending))
        self._emit("status", self._status)

    def _emit(self, event: str, payload: Any) -> None:
        for listener in list(self._listeners):
            try:
                listener(event, payload)
            except Exception:  # a broken observer must not stop the run
                log.exception("listener failed on %s", event)

