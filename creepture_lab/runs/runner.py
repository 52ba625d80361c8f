"""The lab's engine: a GA run in a background thread, steered by commands, watched by events.

The UI never touches the run: it calls the command methods (thread-safe, they only queue),
proposes settings (validated at once, applied by the engine thread at the start of the next
generation), and subscribes to events. Evaluations go to worker processes, so this thread
mostly waits and the server stays responsive.

Runs live in numbered directories under ``out`` (``run-001``, ``run-002``, ...): Reset
starts the next one, so no earlier run's files are overwritten.

What the page shows comes from snapshots the engine hands out (``snapshot``, and the
``population`` event after every generation): copies, so no panel ever reads the GA's
arrays while the engine thread changes them.
"""

from __future__ import annotations

import contextlib
import logging
import queue
import re
import threading
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any

from ..errors import ConfigError, CreeptureError, RunLockedError
from ..model.config import LabConfig, field_info
from ..model.genome import Genome
from .changes import Change
from .evaluation import Evaluator
from .run import Ancestor, Evolution, GenerationStats, Population
from .rundir import RunLock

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
    stretch: int = 1                 # the stretch of settings the next generation runs in


Listener = Callable[[str, Any], None]  # (event, payload)


@dataclass(frozen=True)
class Snapshot:
    """The current run as the page may show it, at one moment."""

    run: Path | None
    config: LabConfig                       # the run's config now
    history: tuple[GenerationStats, ...]
    best: tuple[Genome, LabConfig] | None   # the best so far and the config it scored under
    population: Population | None           # the last evaluated generation
    favourites: tuple[int, ...]             # ranks marked for the next generation
    changes: tuple[Change, ...] = ()        # the run's settings changes, oldest first
    stretches: tuple[StretchSummary, ...] = ()  # each stretch's best, oldest first


@dataclass(frozen=True)
class StretchSummary:
    """One stretch of settings and its best genome, as the page lists them."""

    stretch: int
    first: int          # its first generation
    last: int           # its last generation so far
    fitness: float      # of its best genome
    distance: float
    generation: int     # when that genome was found


class LabRunner:
    """Events: ``status`` (Status), ``generation`` (GenerationStats), ``population``
    (Population), ``best`` (Genome, LabConfig), ``config`` (LabConfig applied), ``changes``
    (the Changes just applied), ``reset`` (run directory), ``favourites`` (ranks),
    ``error`` (message).

    It continues ``resume`` (a run directory) if given; else the newest run under ``out``
    if it was made under ``config`` (or under any config with ``adopt``: no config was
    asked for), else it starts a new one."""

    def __init__(self, config: LabConfig, evaluator: Evaluator, out: str | Path,
                 resume: str | Path | None = None, adopt: bool = False) -> None:
        self.evaluator = evaluator
        self.root = Path(resume).parent if resume is not None else Path(out)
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
        self._favourites: tuple[int, ...] = ()  # for the generation after the current one
        self._source = "lab"         # where the pending settings came from
        self.evolution = self._resume(Path(resume)) if resume is not None else \
            self._open_run(config, resume=True, adopt=adopt)
        self._population = self.evolution.population() if self.evolution.generation else None
        self._thread = threading.Thread(target=self._loop, name="creepture-engine", daemon=True)

    # --- lifecycle ---------------------------------------------------------------------
    def start_thread(self) -> None:
        self._thread.start()
        self._publish_status()

    def shutdown(self) -> None:
        """Stop now: the generation in progress is dropped (its chunks are not waited for),
        the run directory keeps the last complete one and is released."""
        self._stop.set()
        self._commands.put(("stop", None))
        self.evaluator.close(now=True)  # unblocks the engine thread at once
        if self._thread.is_alive():
            self._thread.join(timeout=10)
        self.evolution.close()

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

    def extend(self, generations: int) -> None:
        """Give the run ``generations`` more (a finished run goes on), and run them."""
        if isinstance(generations, bool) or not isinstance(generations, int) or \
                not 1 <= generations <= 100_000:
            raise ConfigError(f"extend by a whole number of generations in [1, 100000]; got "
                              f"{generations!r}")
        with self._lock:
            total = max(self._config.ga.generations, self.evolution.generation) + generations
        self.propose("ga.generations", total)
        self.start()

    def reset(self, seed: int | None = None) -> None:
        self._commands.put(("reset", seed))

    def favour(self, generation: int, ranks: list[int]) -> None:
        """Carry these members of generation ``generation`` (ranks) into the next one as
        elites (steering by hand). Refused if the run has moved past that generation or the
        ranks do not fit; applied when the next generation is bred, and recorded."""
        with self._lock:
            ev = self.evolution
            if generation != ev.generation:
                raise ConfigError(f"generation {generation} is over (the run is at "
                                  f"{ev.generation}): pause, then choose again")
            chosen = sorted({int(r) for r in ranks})
            ev.check_favourites(chosen)
            self._favourites = tuple(chosen)
        self._emit("favourites", self._favourites)

    def propose(self, key: str, value: Any) -> LabConfig:
        """Validate one setting now; the engine applies it from the next generation (or at
        Reset, for settings that change the genome). Raises ConfigError if invalid."""
        self.received.append((time.time(), key, value))
        with self._lock:
            if field_info(key)["reset"]:
                # checked with the other settings waiting for Reset: that is where it lands
                pending = {**self._reset_pending, key: value}
                candidate = self._config.with_overrides(pending)
                pending[key] = candidate.value(key)
                if pending[key] == self._config.value(key):
                    del pending[key]  # back to the value in force: nothing waits
                self._reset_pending = pending
                self._publish_status()  # show "pending until Reset" at once
            else:
                candidate = self._config.with_value(key, value)
                self._check_with_pending(candidate)
                self._config = candidate
        self._commands.put(("config", None))
        return candidate

    def _check_with_pending(self, config: LabConfig) -> None:
        """Refuse a setting in force now that the settings waiting for Reset would not
        take, so that Reset always can."""
        if not self._reset_pending:
            return
        try:
            config.with_overrides(self._reset_pending)
        except ConfigError as exc:
            raise ConfigError(f"{exc} (with {', '.join(sorted(self._reset_pending))} "
                              "waiting for Reset)") from None

    def load_config(self, config: LabConfig, source: str = "lab") -> None:
        """Take a whole config (an upload, a preset, another run's): the settings that can
        change mid-run from the next generation; the others (segments, engine, terrain,
        seed) at the next Reset. ``source`` goes on the record (lab, or resume)."""
        with self._lock:
            current = self.evolution.config
            keep = {key: current.value(key) for key in reset_keys()}
            in_force = config.with_overrides(keep)  # raises before anything changes
            self._source = source
            self._reset_pending = {key: config.value(key) for key in reset_keys()
                                   if config.value(key) != keep[key]}
            self._config = in_force
            self._publish_status()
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

    def snapshot(self) -> Snapshot:
        """History, best genome, population and config of the current run, consistently."""
        with self._lock:
            ev = self.evolution
            return Snapshot(ev.out, ev.config, tuple(ev.history),
                            None if ev.best is None else (ev.best.genome, ev.best_config),
                            self._population, self._favourites, tuple(ev.changes),
                            stretch_summaries(ev))

    def ancestry(self, rank: int = 0) -> list[Ancestor]:
        """The line of a member of the current generation (0: the best), from the record."""
        with self._lock:
            return self.evolution.ancestry(rank)

    def generation_best(self, generation: int) -> Genome | None:
        with self._lock:
            return self.evolution.generation_best(generation)

    def best_yaml(self, stretch: int | None = None) -> str | None:
        """The best genome file of the current run, or of one stretch of its settings
        (serialised only when asked for)."""
        with self._lock:
            return self.evolution.best_yaml(stretch)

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
                if self._stop.is_set():
                    break  # shutting down: the evaluator was closed under the generation
                self._running, self._steps = False, 0
                self._emit("error", str(exc))
                self._publish_status()
            except Exception as exc:  # keep the lab alive; the run directory is intact
                if self._stop.is_set():
                    break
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
            if self.evolution.finished:
                self._emit("error", f"the run is finished at generation "
                           f"{self.evolution.generation}: extend it to go on")
            else:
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
            changes = self.evolution.set_config(config, self._source) \
                if config != self.evolution.config else []
            self._source = "lab"
        if changes:
            self._emit("config", config)
            self._emit("changes", changes)

    def _do_reset(self, seed: int | None) -> None:
        with self._lock:
            overrides = dict(self._reset_pending)
            if seed is not None:
                overrides["ga.seed"] = seed
            config = self._config.with_overrides(overrides) if overrides else self._config
            self._reset_pending.clear()
            self._config = config
            self.evolution.close()
            self.evolution = self._open_run(config)
            self._running, self._steps = False, 0
            self._population, self._favourites = None, ()
        self._emit("reset", self.evolution.out)
        self._emit("config", config)

    def _generation(self) -> None:
        self._apply_config()
        ev = self.evolution
        if ev.finished:
            self._running, self._steps = False, 0
            return
        started = time.perf_counter()
        with self._lock:
            favourites, self._favourites = self._favourites, ()
        if favourites:
            ev.favour(favourites)

        def progress(done: int, total: int) -> None:
            rate = done / max(time.perf_counter() - started, 1e-6)
            self._status = replace(self._status, done=done, asked=total, evals_per_s=rate)
            self._emit("status", self._status)

        self._status = replace(self._status, done=0, asked=0)
        previous_best = ev.best
        before = ev.evaluations
        stats = ev.step(progress)  # unlocked: queries stay instant while it runs
        asked = ev.evaluations - before
        elapsed = time.perf_counter() - started
        population = ev.population()
        with self._lock:
            self._population = population
        if self._steps:
            self._steps -= 1
        if ev.finished:
            self._running = False
        self._emit("generation", stats)
        self._emit("population", population)
        if favourites:
            self._emit("favourites", ())
        if ev.best is not None and ev.best is not previous_best:
            self._emit("best", (ev.best.genome, ev.best_config))
        self._publish_status(rate=asked / max(elapsed, 1e-6), seconds=elapsed)

    # --- helpers -----------------------------------------------------------------------
    def _resume(self, path: Path) -> Evolution:
        """Continue the run in ``path`` under its own settings (the ones changed last
        included); a one-line RunError if it cannot be."""
        ev = Evolution.resume(path, self.evaluator)
        self._config = ev.config
        self.resumed = True
        return ev

    def _open_run(self, config: LabConfig, resume: bool = False,
                  adopt: bool = False) -> Evolution:
        """A new numbered run; with ``resume``, continue the newest one if it was made under
        this same config, or under any with ``adopt`` (another config starts a new run
        beside it: nothing is mixed). A newest run with no generation is started afresh in
        its own directory, so no empty runs pile up."""
        self.root.mkdir(parents=True, exist_ok=True)
        numbers = [int(m.group(1)) for p in self.root.iterdir()
                   if (m := re.fullmatch(r"run-(\d{3,})", p.name))]
        latest = self.root / f"run-{max(numbers):03d}" if numbers else None
        if latest is not None and resume and (latest / "checkpoint.npz").exists():
            try:
                ev = Evolution.resume(latest, self.evaluator)
                if adopt or (ev.config.evaluation_key() == config.evaluation_key() and
                             ev.config.body.segments == config.body.segments):
                    self._config = ev.config
                    self.resumed = True
                    return ev
                ev.close()
                log.warning("%s was made under another config: starting a new run (continue "
                            "it with: creepture-lab serve --resume %s)", latest, latest)
            except CreeptureError as exc:  # e.g. another process is writing it
                log.warning("not resuming %s: %s", latest, exc)
        number = max(numbers) + 1 if numbers else 1
        if latest is not None and resume and not (latest / "checkpoint.npz").exists():
            number = max(numbers)  # the newest never ran a generation: use its directory
        while True:  # the next number no other process has taken
            path = self.root / f"run-{number:03d}"
            if not RunLock.held_by_other(path):
                with contextlib.suppress(RunLockedError):  # taken meanwhile: the next
                    return Evolution(config, self.evaluator, path)
            number += 1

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
            asked=self._status.asked, pending=dict(self._reset_pending), stretch=ev.stretch)
        self._emit("status", self._status)

    def _emit(self, event: str, payload: Any) -> None:
        """Tell every listener (on the engine thread: listeners must be quick)."""
        for listener in list(self._listeners):
            try:
                listener(event, payload)
            except Exception:  # a broken observer must not stop the run
                log.exception("listener failed on %s", event)



def stretch_summaries(ev: Evolution) -> tuple[StretchSummary, ...]:
    """Each stretch of the run that has a best, with its generations."""
    first = {1: 1} | {c.stretch: c.generation for c in reversed(ev.changes)}
    ran = sorted(ev.stretches)
    out = []
    for i, k in enumerate(ran):
        last = first.get(ran[i + 1], ev.generation + 1) - 1 if i + 1 < len(ran) \
            else ev.generation
        kept = ev.stretches[k].best
        out.append(StretchSummary(k, first.get(k, 1), last, kept.fitness, kept.extra.distance,
                                  kept.generation))
    return tuple(out)


def reset_keys() -> tuple[str, ...]:
    """The settings that change the genome or the world: they wait for a Reset."""
    return tuple(f"{section}.{f.name}" for section, cls in LabConfig.SECTIONS.items()
                 for f in fields(cls) if f.metadata.get("reset"))
