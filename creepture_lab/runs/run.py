"""A run: the loop that asks the search (the GA, or MAP-Elites: ``search``), evaluates,
tells, and keeps its run directory (``rundir``) current after every generation.

``Evolution`` is the one writer of its directory (it holds the directory's lock until
``close``). It keeps in memory only the current population and the history rows; each
generation's best genome and every member's lineage go to ``generations.bin`` and are read
back from there when asked for, so a long run does not grow in memory.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
import time
import warnings
from collections import deque
from collections.abc import Callable, Iterable
from dataclasses import dataclass, fields
from pathlib import Path
from types import TracebackType
from typing import Any

import numpy as np

from .. import __version__
from ..errors import ConfigError, RunError
from ..model.config import LabConfig
from ..model.genome import Genome, SavedGenome
from ..model.numerics import machine
from ..model.simulation import Evaluation
from ..model.yamlio import dump_yaml, load_yaml, read_text, write_atomic
from ..search.ga import Best, Lineage, check_favourites, diversity
from ..search.interface import Search, make_search
from ..search.repertoire import ARCHIVE_FILE
from .changes import (
    BESTS_DIR,
    CHANGES_FILE,
    LENGTH_KEYS,
    Change,
    config_diff,
    parse_changes,
    stretch_file,
)
from .evaluation import Evaluator, Progress
from .lifecycle import check_stop, signals_held
from .rundir import AppendFile, RunLock, pack_record, read_records, read_steering, write_group

CHECKPOINT_FORMAT = "creepture-checkpoint/2"
MACHINE_FILE = "machine.yaml"
START_FILE = "start.yaml"  # the genome a run started from (evolve --from), if any
ANCESTRY_DEPTH = 500  # generations of lineage kept in memory for ancestry (all are on disk)
_LINEAGE_KEYS = ("fitness", "parent", "partner", "from_partner", "mutations", "carried",
                 "favourite")


@dataclass(frozen=True)
class GenerationStats:
    """One row of history.csv. ``evaluations`` and ``wall_seconds`` are cumulative over the
    run (time spent evaluating, pauses excluded); ``weight_diversity`` is the population's
    mean pairwise Hamming distance of the weights (a fraction), ``state_spread`` the mean
    standard deviation of its initial-state genes; ``window_seconds`` the fitness window the
    generation was evaluated over. A map-elites run's population is its archive's elites,
    and its rows add ``coverage`` (the fraction of the grid's cells filled) and
    ``qd_score`` (the sum over filled cells of fitness - ``search.qd_offset``)."""

    generation: int
    best_fitness: float
    mean_fitness: float
    worst_fitness: float
    best_distance: float
    evaluations: int
    wall_seconds: float
    weight_diversity: float = math.nan
    state_spread: float = math.nan
    window_seconds: float = math.nan
    coverage: float = math.nan
    qd_score: float = math.nan
    stretch: int = 1  # the settings in force (changes.jsonl): 1 = the run's first


_ALL_COLUMNS = tuple(f.name for f in fields(GenerationStats))
HISTORY_COLUMNS = (*_ALL_COLUMNS[:_ALL_COLUMNS.index("coverage")], "stretch")  # a GA run's
QD_HISTORY_COLUMNS = (*HISTORY_COLUMNS, "coverage", "qd_score")  # a map-elites run's
_INT_COLUMNS = {"generation", "evaluations", "stretch"}


def history_csv(rows: Iterable[GenerationStats]) -> str:
    """history.csv's text for these rows (header included; the map-elites columns if any
    row has them)."""
    rows = list(rows)
    columns = QD_HISTORY_COLUMNS if any(not math.isnan(r.coverage) for r in rows) \
        else HISTORY_COLUMNS
    return history_header(columns) + "".join(history_line(r, columns) for r in rows)


def history_header(columns: tuple[str, ...] = HISTORY_COLUMNS) -> str:
    return ",".join(columns) + "\n"


def history_line(row: GenerationStats, columns: tuple[str, ...] = HISTORY_COLUMNS) -> str:
    return ",".join(repr(getattr(row, c)) for c in columns) + "\n"


def header_columns(path: Path) -> tuple[str, ...] | None:
    """The columns a history.csv was written with (an older run's lack the newer ones)."""
    try:
        with open(path, encoding="utf-8") as f:
            first = f.readline()
    except FileNotFoundError:
        return None
    names = tuple(first.strip().split(","))
    return names if first.endswith("\n") and set(names) <= set(_ALL_COLUMNS) else None


def read_history(path: str | os.PathLike[str], limit: int | None = None
                 ) -> list[GenerationStats]:
    """The rows of a history.csv (up to byte ``limit``); rows of older runs without the
    newer columns get NaN there, and a torn last line is ignored."""
    try:
        data = Path(path).read_bytes()[:limit]
    except FileNotFoundError:
        return []
    text = data.decode("utf-8", "replace")
    if not text.endswith("\n"):
        text = text[:text.rfind("\n") + 1]
    rows = []
    for item in csv.DictReader(io.StringIO(text)):
        try:
            values = {k: (int(v) if k in _INT_COLUMNS else float(v))
                      for k, v in item.items() if k in _ALL_COLUMNS and v not in (None, "")}
            rows.append(GenerationStats(**values))  # type: ignore[arg-type]
        except (TypeError, ValueError):
            break
    return rows


def population_stats(fitness: np.ndarray, extras: list[Evaluation | None]) -> tuple[float, ...]:
    """(best, mean, worst, best's distance) over the valid members of a sorted population."""
    valid = fitness[np.isfinite(fitness)]
    if valid.size == 0:
        return (-math.inf, -math.inf, -math.inf, math.nan)
    best_extra = extras[0]
    return (float(valid[0]), float(valid.mean()), float(valid[-1]),
            best_extra.distance if best_extra is not None else math.nan)


@dataclass(frozen=True)
class Population:
    """The current generation, sorted by fitness (rank 0 = best): a copy, safe to keep."""

    generation: int
    weights: np.ndarray
    states: np.ndarray
    fitness: np.ndarray
    distance: np.ndarray
    elites: int
    lineage: Lineage

    def genome(self, rank: int) -> Genome:
        return Genome(self.weights[rank], self.states[rank])


@dataclass(frozen=True)
class Ancestor:
    """One step of a member's ancestry: the member itself at ``generation`` and ``rank``."""

    generation: int
    rank: int
    fitness: float
    parent: int          # its rank in the generation before, -1: fresh random genes
    partner: int         # the elite it was crossed with, -1: none
    from_partner: float  # fraction of its genes from the partner
    mutations: int
    carried: bool        # passed unchanged as an elite
    favourite: bool      # ... because it was chosen by hand


@dataclass(frozen=True)
class StretchBest:
    """The fittest genome evaluated in one stretch of settings (``changes``), with the
    config it was scored under (so it replays to its fitness)."""

    stretch: int
    best: Best
    config: LabConfig


class Evolution:
    """One run under a config, evaluated by an evaluator, optionally kept in a directory
    (which it locks: use it as a context manager, or call ``close``). The search is the
    config's ``search.algorithm``: the GA, or MAP-Elites (whose directory also keeps
    ``archive.npz``, read by ``Repertoire``).

    Settings changed mid-run (``set_config``) are recorded in ``changes.jsonl``; each
    change starts a new stretch, whose best genome is kept (``bests/``). ``best`` is the
    fittest of them all, so best.yaml never gets worse when settings change."""

    def __init__(self, config: LabConfig, evaluator: Evaluator,
                 out: str | Path | None = None, *, start: Genome | None = None,
                 _resuming: bool = False) -> None:
        self.config = config
        self.evaluator = evaluator
        self.search = make_search(config, start)
        self._columns = QD_HISTORY_COLUMNS if config.search.algorithm == "map-elites" \
            else HISTORY_COLUMNS
        self.history: list[GenerationStats] = []
        self.evaluations = 0
        self.wall_seconds = 0.0
        self.stretch = 1               # the stretch the next generation runs in
        self.changes: list[Change] = []
        self.stretches: dict[int, StretchBest] = {}
        self.out = Path(out) if out is not None else None
        self._lock: RunLock | None = None
        self._unsaved: list[tuple[bytes, bytes]] = []  # (history line, record) not on disk
        self._pending_favourites: list[int] | None = None
        self._lineage: deque[tuple[int, dict[str, np.ndarray]]] = deque(maxlen=ANCESTRY_DEPTH)
        if self.out is not None and not _resuming:
            try:
                self.out.mkdir(parents=True, exist_ok=True)
            except OSError as exc:
                raise RunError(f"cannot create run directory {self.out}: {exc.strerror}") \
                    from None
            self._lock_directory()
            for name in ("history.csv", "generations.bin", "steering.jsonl", "checkpoint.npz",
                         "best.yaml", ARCHIVE_FILE, CHANGES_FILE, START_FILE):
                (self.out / name).unlink(missing_ok=True)  # a fresh run in an old directory
            for old in self.out.glob(f"{BESTS_DIR}/stretch-*.yaml"):
                old.unlink(missing_ok=True)
            started = [] if start is None else [(self.out / START_FILE,
                                                 start.to_yaml(config).encode())]
            write_group([(self.out / "config.yaml", config.to_yaml().encode()),
                         (self.out / "history.csv", history_header(self._columns).encode()),
                         (self.out / MACHINE_FILE, _machines_text(self.out, 1).encode()),
                         *started])

    def _note_machine(self) -> None:
        """machine.yaml: the machine each part of the run was computed on (a resume on
        another machine adds one)."""
        assert self.out is not None
        write_atomic(self.out / MACHINE_FILE, _machines_text(self.out, self.generation + 1))

    def _lock_directory(self) -> None:
        assert self.out is not None
        lock = RunLock(self.out)
        lock.acquire()
        self._lock = lock

    # --- lifecycle ----------------------------------------------------------------------
    def close(self) -> None:
        """Release the directory (its files stay as the last complete generation)."""
        if self._lock is not None:
            self._lock.release()
            self._lock = None

    def __enter__(self) -> Evolution:
        return self

    def __exit__(self, kind: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()

    # --- state --------------------------------------------------------------------------
    @property
    def ga(self) -> Search:
        """Deprecated: ``search`` (the name from before MAP-Elites; kept for one release)."""
        warnings.warn("Evolution.ga is deprecated: use Evolution.search", DeprecationWarning,
                      stacklevel=2)
        return self.search

    @property
    def generation(self) -> int:
        return self.search.generation

    @property
    def finished(self) -> bool:
        return self.search.generation >= self.config.ga.generations

    @property
    def best(self) -> Best | None:
        """The fittest genome of the run, over every stretch of settings."""
        top = self.top_stretch()
        return None if top is None else top.best

    @property
    def best_config(self) -> LabConfig:
        """The config ``best`` was scored under."""
        top = self.top_stretch()
        return self.config if top is None else top.config

    def top_stretch(self) -> StretchBest | None:
        """The stretch whose best is the run's (the earlier one on a tie)."""
        return max(self.stretches.values(), key=lambda s: s.best.fitness, default=None)

    @property
    def saved(self) -> bool:
        """Whether every finished generation is on disk (False after a failed write)."""
        return not self._unsaved

    def set_config(self, config: LabConfig, source: str = "lab") -> list[Change]:
        """New settings from the next generation (see GeneticAlgorithm.set_config), on the
        record: each changed key goes to changes.jsonl, from ``source`` (lab, cli,
        resume). The changes start a new stretch, unless the current one has not run yet."""
        diff = config_diff(self.config, config)
        if not diff:
            return []
        self.search.set_config(config)
        ran = bool(self.history) and self.history[-1].stretch == self.stretch
        if ran and any(key not in LENGTH_KEYS for key, _, _ in diff):
            self.stretch += 1
        changes = [Change(self.generation + 1, key, old, new, source, self.stretch)
                   for key, old, new in diff]
        self.config = config
        self.changes.extend(changes)
        if self.out is not None:
            AppendFile(self.out / CHANGES_FILE).append(b"".join(c.line() for c in changes))
            write_atomic(self.out / "config.yaml", config.to_yaml())
        return changes

    def favour(self, ranks: Iterable[int]) -> None:
        """Carry these members of the current generation (ranks, 0 = best) into the next one
        as elites, whatever their fitness; recorded in steering.jsonl when applied."""
        chosen = sorted({int(r) for r in ranks})
        self.check_favourites(chosen)
        self._pending_favourites = chosen or None

    def check_favourites(self, chosen: list[int]) -> None:
        """Refuse favourites the next generation cannot carry (a one-line ConfigError)."""
        if chosen and self.config.search.algorithm != "ga":
            self.search.favour(chosen)  # a search without favourites says so
        check_favourites(chosen, len(self.search.fitness), self.config.ga.elites)

    # --- the loop -----------------------------------------------------------------------
    def step(self, progress: Progress | None = None) -> GenerationStats:
        """Run one generation and record it. A stop's safe point (``lifecycle``): at its
        start, in the evaluator's waits, and right after its commit."""
        check_stop()
        if self._unsaved:
            self.save()  # a generation that could not be written yet: try again first
        start = time.perf_counter()
        self._apply_favourites()
        genomes = self.search.ask()
        config = self.search.evaluation_config
        results = self.evaluator.evaluate(genomes, config, progress)
        previous_best = self.search.best
        self.search.tell([r.fitness for r in results], results)
        self._keep_best(config, changed=self.search.best is not previous_best)
        self.evaluations += len(genomes)
        self.wall_seconds += time.perf_counter() - start
        best, mean, worst, distance = population_stats(self.search.fitness, self.search.extras)
        hamming, spread = diversity(self.search.weights, self.search.states)
        stats = GenerationStats(self.search.generation, best, mean, worst, distance,
                                self.evaluations, round(self.wall_seconds, 3), hamming, spread,
                                config.fitness.seconds, **self.search.columns(),
                                stretch=self.stretch)
        self.history.append(stats)
        self._lineage.append((self.search.generation, {"fitness": self.search.fitness.copy(),
                                                   **self.search.lineage.arrays()}))
        if self.out is not None:
            self._unsaved.append((history_line(stats, self._columns).encode(), self._record()))
            self.save()
        return stats

    def _keep_best(self, config: LabConfig, changed: bool) -> None:
        """The search's best becomes its stretch's when it is new, or when the stretch has
        none yet (a best carried over keeps its fitness: the evaluation did not change).
        A best with a draw (``ga.elite_fitness: worst``) may be lower than the one it
        replaces (scored again), and was scored under that draw."""
        best = self.search.best
        kept = self.stretches.get(self.stretch)
        if best is None or (kept is not None and not changed):
            return
        if kept is None or best.fitness > kept.best.fitness or best.draw is not None:
            scored = config if changed else self._config_of(best, config)
            if changed and best.draw is not None:
                scored = self.config.with_overrides(best.draw)
            self.stretches[self.stretch] = StretchBest(self.stretch, best, scored)

    def _config_of(self, best: Best, fallback: LabConfig) -> LabConfig:
        """The config a carried-over best was scored under: its earlier stretch's."""
        for kept in self.stretches.values():
            if kept.best is best:
                return kept.config
        return fallback

    def run(self, progress: Progress | None = None,
            on_generation: Callable[[GenerationStats], None] | None = None) -> None:
        while not self.finished:
            stats = self.step(progress)
            if on_generation:
                on_generation(stats)

    def _apply_favourites(self) -> None:
        coming = self.search.generation + 1
        favourites = self._pending_favourites
        if favourites is not None and self.out is not None:
            line = json.dumps({"generation": coming, "favourites": favourites}) + "\n"
            AppendFile(self.out / "steering.jsonl").append(line.encode())
        elif favourites is None and self.out is not None:
            favourites = read_steering(self.out / "steering.jsonl").get(coming)
        self._pending_favourites = None
        if favourites:
            self.search.favour(favourites)

    # --- reading the record ---------------------------------------------------------------
    def population(self) -> Population:
        ga = self.search
        distance = np.array([math.nan if e is None else e.distance for e in ga.extras])
        return Population(ga.generation, ga.weights.copy(), ga.states.copy(),
                          ga.fitness.copy(), distance, ga.elite_count,
                          ga.lineage.take(np.arange(len(ga.fitness))))

    def records(self) -> list[dict[str, np.ndarray]]:
        """Every generation's record (generations.bin), oldest first."""
        if self.out is None:
            return []
        return list(read_records(self.out / "generations.bin"))

    def generation_best(self, generation: int) -> Genome | None:
        """The best genome of a past generation (1 = the first), from generations.bin."""
        if self.out is None or not 1 <= generation <= self.generation:
            return None
        for record in read_records(self.out / "generations.bin"):
            if int(record["generation"]) == generation:
                return Genome(record["best_weights"], record["best_states"])
        return None

    def ancestry(self, rank: int = 0) -> list[Ancestor]:
        """The line of ``rank`` (0: the current best) back through the generations (the last
        ANCESTRY_DEPTH of them): each step the member it started from."""
        records = dict(self._lineage)
        line: list[Ancestor] = []
        generation = self.generation
        while generation in records and rank >= 0:
            r = records[generation]
            if rank >= len(r["fitness"]):
                break
            line.append(Ancestor(generation, rank, float(r["fitness"][rank]),
                                 int(r["parent"][rank]), int(r["partner"][rank]),
                                 float(r["from_partner"][rank]), int(r["mutations"][rank]),
                                 bool(r["carried"][rank]), bool(r["favourite"][rank])))
            rank = int(r["parent"][rank])
            generation -= 1
        return line

    # --- files ---------------------------------------------------------------------------
    def best_yaml(self, stretch: int | None = None) -> str | None:
        """best.yaml's text: the run's best, or the best of ``stretch``; it names its
        stretch, and its config is the one it was scored under."""
        kept = self.top_stretch() if stretch is None else self.stretches.get(stretch)
        if kept is None:
            return None
        best, extra = kept.best, kept.best.extra
        result = {"fitness": best.fitness, "distance": extra.distance, "energy": extra.energy,
                  "generation": best.generation, "seed": kept.config.ga.seed,
                  "stretch": kept.stretch}
        return SavedGenome(best.genome, kept.config, result, machine=machine()).to_yaml()

    def _best_files(self) -> list[tuple[Path, bytes]]:
        """best.yaml, and each stretch's best once the settings have changed."""
        assert self.out is not None
        text = self.best_yaml()
        if text is None:
            return []
        files = [(self.out / "best.yaml", text.encode())]
        if len(self.stretches) > 1 or self.stretch > 1:
            (self.out / BESTS_DIR).mkdir(exist_ok=True)
            files += [(self.out / stretch_file(k), (self.best_yaml(k) or "").encode())
                      for k in sorted(self.stretches)]
        return files

    def _record(self) -> bytes:
        ga = self.search
        return pack_record({"generation": np.array(ga.generation),
                            "best_weights": ga.weights[0], "best_states": ga.states[0],
                            "fitness": ga.fitness, **ga.lineage.arrays()})

    def save(self) -> None:
        """Commit the finished generations not yet on disk, as one group (``rundir``). On a
        failed write the directory keeps the last committed generation and this raises a
        one-line RunError; the run can go on and ``save`` again."""
        assert self.out is not None
        with signals_held():  # a stop signal waits for the commit to end: all or nothing
            self._commit()

    def _commit(self) -> None:
        assert self.out is not None
        history, journal = AppendFile(self.out / "history.csv"), \
            AppendFile(self.out / "generations.bin")
        sizes = history.size(), journal.size()
        try:
            for line, record in self._unsaved:
                history.append(line)
                journal.append(record)
            files = [*self._best_files(),
                     *((self.out / name, data) for name, data in self.search.files().items())]
            files.append((self.out / "checkpoint.npz", self._checkpoint(history.size(),
                                                                         journal.size())))
            write_group(files)  # the checkpoint last: it says what the directory holds
        except RunError as exc:
            history.cut(sizes[0])
            journal.cut(sizes[1])
            committed = self.generation - len(self._unsaved)
            raise RunError(f"{exc}; {self.out} still holds generation {committed}, whole "
                           "(free some space, then go on or resume)") from None
        self._unsaved.clear()

    def _checkpoint(self, history_bytes: int, journal_bytes: int) -> bytes:
        ga = self.search
        best = ga.best
        meta = {
            "format": CHECKPOINT_FORMAT, "version": __version__,
            "config": self.config.to_yaml(), "best_config": self.best_config.to_yaml(),
            "rng": ga.rng.bit_generator.state, "generation": ga.generation,
            "evaluations": self.evaluations, "wall_seconds": self.wall_seconds,
            "history_bytes": history_bytes, "journal_bytes": journal_bytes,
            "changes_bytes": AppendFile(self.out / CHANGES_FILE).size() if self.out else 0,
            "best": None if best is None else _best_meta(best),
            "stretch": self.stretch,
            "stretches": [{"stretch": k, "config": kept.config.to_yaml(), **_best_meta(kept.best)}
                          for k, kept in sorted(self.stretches.items())],
        }
        arrays: dict[str, Any] = dict(meta=np.array(json.dumps(meta)), **ga.state_arrays())
        if best is not None:
            arrays.update(best_weights=best.genome.weights, best_states=best.genome.initial_state)
        kept_bests = [kept.best.genome for _, kept in sorted(self.stretches.items())]
        if kept_bests:
            arrays.update(stretch_weights=np.stack([g.weights for g in kept_bests]),
                          stretch_states=np.stack([g.initial_state for g in kept_bests]))
        buf = io.BytesIO()
        np.savez(buf, **arrays)
        return buf.getvalue()

    @classmethod
    def resume(cls, out: str | Path, evaluator: Evaluator) -> Evolution:
        """Continue the run in ``out`` from its last complete generation (refused if
        another process is writing it)."""
        out = Path(out)
        path = out / "checkpoint.npz"
        if not path.exists():
            raise RunError(f"{out} has no checkpoint.npz: nothing to resume")
        lock = RunLock(out)
        lock.acquire()
        try:
            run = cls._load(out, path, evaluator)
        except BaseException:
            lock.release()
            raise
        run._lock = lock
        return run

    @classmethod
    def _load(cls, out: Path, path: Path, evaluator: Evaluator) -> Evolution:
        arrays, meta = _read_checkpoint(path)
        if meta.get("version") != __version__:
            raise RunError(f"{out} was written by creepture-lab {meta.get('version')}; this is "
                           f"{__version__}: start a new run")
        config = LabConfig.from_yaml(meta["config"])
        changes = AppendFile(out / CHANGES_FILE)
        committed = meta.get("changes_bytes", changes.size())
        waiting = parse_changes(_tail(changes.path, committed))  # made after the checkpoint
        on_disk = LabConfig.from_yaml(read_text(out / "config.yaml", "config", ConfigError))
        if on_disk != config and (not waiting or on_disk != config.with_overrides(
                {c.key: c.new for c in waiting})):
            raise RunError(f"{out}/config.yaml differs from the config its checkpoint was "
                           "written under: refusing to mix runs")
        run = cls(config, evaluator, out, _resuming=True)
        run._columns = header_columns(out / "history.csv") or run._columns
        run.evaluations, run.wall_seconds = meta["evaluations"], meta["wall_seconds"]
        run.changes = parse_changes(_head(changes.path, committed))
        run.stretch = meta.get("stretch", 1)
        # What was appended after the checkpoint (a crash in between) is not part of the run.
        AppendFile(out / "history.csv").cut(meta["history_bytes"])
        AppendFile(out / "generations.bin").cut(meta["journal_bytes"])
        run.history = read_history(out / "history.csv")
        for record in read_records(out / "generations.bin"):
            run._lineage.append((int(record["generation"]),
                                 {k: record[k] for k in _LINEAGE_KEYS}))
        ga = run.search
        ga.rng.bit_generator.state = meta["rng"]
        ga.generation = meta["generation"]
        ga.load_state(arrays)
        if meta["best"] is not None:
            ga.best = _best_from(meta["best"], arrays["best_weights"], arrays["best_states"])
        run._load_stretches(meta, arrays)
        for stale in out.glob(".*.tmp"):  # a write that a crash interrupted
            stale.unlink(missing_ok=True)
        # best.yaml (and the archive) as of the checkpoint
        files = [*run._best_files(), *((out / name, data) for name, data in ga.files().items())]
        if files:
            write_group(files)
        if waiting:  # set after the last generation, before the stop: in force, as recorded
            pending = config.with_overrides({c.key: c.new for c in waiting})
            ga.set_config(pending)
            run.config, run.stretch = pending, waiting[-1].stretch
            run.changes += waiting
        run._note_machine()
        return run

    def _load_stretches(self, meta: dict[str, Any], arrays: dict[str, np.ndarray]) -> None:
        """Each stretch's best, from the checkpoint (a checkpoint from before stretches:
        the search's best is stretch 1's, under the best config it names)."""
        ga = self.search
        kept = meta.get("stretches")
        if kept is None:
            if ga.best is not None:
                self.stretches[1] = StretchBest(1, ga.best,
                                                LabConfig.from_yaml(meta["best_config"]))
            return
        for i, item in enumerate(kept):
            best = _best_from(item, arrays["stretch_weights"][i], arrays["stretch_states"][i])
            if ga.best is not None and _same_best(best, ga.best):
                best = ga.best  # one object, as in the run that wrote the checkpoint
            self.stretches[item["stretch"]] = StretchBest(item["stretch"], best,
                                                          LabConfig.from_yaml(item["config"]))


def _read_checkpoint(path: Path) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
    """A checkpoint's arrays and metadata (a one-line RunError if it is not one)."""
    try:
        with np.load(io.BytesIO(read_text(path, "checkpoint", RunError)),
                     allow_pickle=False) as data:
            arrays = {k: data[k] for k in data.files}
        meta = json.loads(str(arrays["meta"]))
    except (OSError, ValueError, KeyError) as exc:
        raise RunError(f"{path} is not a readable checkpoint ({exc})") from None
    if meta.get("format") != CHECKPOINT_FORMAT:
        raise RunError(f"{path} is not a {CHECKPOINT_FORMAT} checkpoint (written by "
                       "another version: start a new run)")
    return arrays, meta


@dataclass(frozen=True)
class LastPopulation:
    """What a run's checkpoint holds of its last generation: the population (genomes of
    the run's body) with its fitness, the run's champion, and the config in force."""

    generation: int
    weights: np.ndarray
    states: np.ndarray
    fitness: np.ndarray
    champion: Best | None
    config: LabConfig


def last_population(out: str | Path) -> LastPopulation:
    """Read a run directory's last population from its checkpoint, without resuming (the
    directory is not written). Refused, in one line, for a run without one of direct
    genomes (map-elites keeps an archive; wave genes are not the body's genomes)."""
    out = Path(out)
    path = out / "checkpoint.npz"
    if not path.exists():
        raise RunError(f"{out} has no checkpoint.npz: its last population is not kept "
                       "(committed runs leave it out; run the run again to remake it)")
    arrays, meta = _read_checkpoint(path)
    config = LabConfig.from_yaml(meta["config"])
    segments = 2 * config.body.segments
    weights = arrays.get("weights")
    if config.search.algorithm == "map-elites" or weights is None or \
            weights.shape[1:] != (segments, segments) or \
            not _direct_genes(config, arrays, int(meta["generation"])):
        raise RunError(f"{out} holds no population of {config.body.segments}-segment "
                       "genomes (a map-elites run, or a wave-gene run before its switch): "
                       "pick reads a GA, CMA-ES or HybrID run's last population")
    champion = None if meta["best"] is None else \
        _best_from(meta["best"], arrays["best_weights"], arrays["best_states"])
    return LastPopulation(int(meta["generation"]), weights, arrays["states"],
                          arrays["fitness"], champion, config)


def _direct_genes(config: LabConfig, arrays: dict[str, np.ndarray], generation: int) -> bool:
    """Whether a checkpoint's population is of direct genes: wave genes hold a 2-segment
    genome's shape, the body's own at 2 segments, so the shape alone does not tell."""
    genome = config.genome
    if genome.encoding == "direct":
        return True
    if not genome.switch_after:
        return False
    if "hybrid_switched_at" in arrays:
        return int(arrays["hybrid_switched_at"]) >= 0
    return generation >= genome.switch_after  # written before the switch was recorded


def _best_meta(best: Best) -> dict[str, Any]:
    drawn = {} if best.draw is None else {"draw": best.draw}
    return {"fitness": best.fitness, "generation": best.generation,
            "distance": best.extra.distance, "energy": best.extra.energy, **drawn}


def _best_from(item: dict[str, Any], weights: np.ndarray, states: np.ndarray) -> Best:
    return Best(Genome(weights, states), item["fitness"],
                Evaluation(item["fitness"], item["distance"], item["energy"]),
                item["generation"], item.get("draw"))


def _same_best(a: Best, b: Best) -> bool:
    return a.fitness == b.fitness and a.generation == b.generation and a.genome == b.genome


def _head(path: Path, size: int) -> bytes:
    try:
        with open(path, "rb") as f:
            return f.read(size)
    except FileNotFoundError:
        return b""


def _tail(path: Path, start: int) -> bytes:
    try:
        with open(path, "rb") as f:
            f.seek(start)
            return f.read()
    except FileNotFoundError:
        return b""


def _machines_text(out: Path, from_generation: int) -> str:
    """machine.yaml's text: the entries already there (a fresh run: none), and this
    machine's from ``from_generation`` on, unless the last entry is this machine already."""
    entries: list[Any] = []
    path = out / MACHINE_FILE
    if from_generation > 1 and path.exists():
        try:
            entries = list(load_yaml(path.read_bytes(), "machine.yaml").get("machines", []))
        except (ConfigError, OSError, AttributeError, TypeError):
            entries = []  # unreadable: start the list again rather than refuse the resume
    here = machine()
    last = entries[-1] if entries and isinstance(entries[-1], dict) else {}
    if {k: v for k, v in last.items() if k != "from_generation"} != here:
        entries.append({"from_generation": from_generation, **here})
    return dump_yaml({"machines": entries})
