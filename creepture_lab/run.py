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
import time
from collections import deque
from collections.abc import Callable, Iterable
from dataclasses import astuple, dataclass, fields
from pathlib import Path
from types import TracebackType
from typing import Any

import numpy as np

from . import __version__
from .config import LabConfig
from .errors import ConfigError, RunError
from .evaluation import Evaluator, Progress
from .ga import Best, Lineage, diversity
from .genome import Genome, SavedGenome
from .lifecycle import signals_held
from .repertoire import ARCHIVE_FILE
from .rundir import AppendFile, RunLock, pack_record, read_records, read_steering, write_group
from .search import Search, make_search
from .simulation import Evaluation
from .yamlio import read_text, write_atomic

CHECKPOINT_FORMAT = "creepture-checkpoint/2"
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


_ALL_COLUMNS = tuple(f.name for f in fields(GenerationStats))
HISTORY_COLUMNS = _ALL_COLUMNS[:_ALL_COLUMNS.index("coverage")]  # a GA run's
QD_HISTORY_COLUMNS = _ALL_COLUMNS  # a map-elites run's
_INT_COLUMNS = {"generation", "evaluations"}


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
    values = astuple(row)[:len(columns)]
    return ",".join(repr(v) for v in values) + "\n"


def read_history(path: Path, limit: int | None = None) -> list[GenerationStats]:
    """The rows of a history.csv (up to byte ``limit``); rows of older runs without the
    newer columns get NaN there, and a torn last line is ignored."""
    try:
        data = path.read_bytes()[:limit]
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


class Evolution:
    """One run under a config, evaluated by an evaluator, optionally kept in a directory
    (which it locks: use it as a context manager, or call ``close``). The search is the
    config's ``search.algorithm``: the GA, or MAP-Elites (whose directory also keeps
    ``archive.npz``, read by ``Repertoire``)."""

    def __init__(self, config: LabConfig, evaluator: Evaluator,
                 out: str | Path | None = None, *, _resuming: bool = False) -> None:
        self.config = config
        self.evaluator = evaluator
        self.search = make_search(config)
        self._columns = QD_HISTORY_COLUMNS if config.search.algorithm == "map-elites" \
            else HISTORY_COLUMNS
        self.history: list[GenerationStats] = []
        self.evaluations = 0
        self.wall_seconds = 0.0
        self.best_config = config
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
                         "best.yaml", ARCHIVE_FILE):
                (self.out / name).unlink(missing_ok=True)  # a fresh run in an old directory
            write_group([(self.out / "config.yaml", config.to_yaml().encode()),
                         (self.out / "history.csv", history_header(self._columns).encode())])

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
        """The search (named for the GA, which it was before MAP-Elites came)."""
        return self.search

    @property
    def generation(self) -> int:
        return self.ga.generation

    @property
    def finished(self) -> bool:
        return self.ga.generation >= self.config.ga.generations

    @property
    def best(self) -> Best | None:
        return self.ga.best

    @property
    def saved(self) -> bool:
        """Whether every finished generation is on disk (False after a failed write)."""
        return not self._unsaved

    def set_config(self, config: LabConfig) -> None:
        """New settings from the next generation (see GeneticAlgorithm.set_config)."""
        self.ga.set_config(config)
        self.config = config
        if self.out is not None:
            write_atomic(self.out / "config.yaml", config.to_yaml())

    def favour(self, ranks: Iterable[int]) -> None:
        """Carry these members of the current generation (ranks, 0 = best) into the next one
        as elites, whatever their fitness; recorded in steering.jsonl when applied."""
        chosen = sorted({int(r) for r in ranks})
        if chosen and self.config.search.algorithm != "ga":
            self.ga.favour(chosen)  # a search without favourites says so
        if chosen and not (chosen[0] >= 0 and chosen[-1] < len(self.ga.fitness)):
            raise ConfigError(f"favourites must be ranks in [0, {len(self.ga.fitness) - 1}]")
        if len(chosen) > self.config.ga.elites:
            raise ConfigError(f"at most ga.elites = {self.config.ga.elites} favourites")
        self._pending_favourites = chosen or None

    # --- the loop -----------------------------------------------------------------------
    def step(self, progress: Progress | None = None) -> GenerationStats:
        """Run one generation and record it."""
        if self._unsaved:
            self.save()  # a generation that could not be written yet: try again first
        start = time.perf_counter()
        self._apply_favourites()
        genomes = self.ga.ask()
        config = self.ga.evaluation_config
        results = self.evaluator.evaluate(genomes, config, progress)
        previous_best = self.ga.best
        self.ga.tell([r.fitness for r in results], results)
        if self.ga.best is not previous_best:
            self.best_config = config
        self.evaluations += len(genomes)
        self.wall_seconds += time.perf_counter() - start
        best, mean, worst, distance = population_stats(self.ga.fitness, self.ga.extras)
        hamming, spread = diversity(self.ga.weights, self.ga.states)
        stats = GenerationStats(self.ga.generation, best, mean, worst, distance,
                                self.evaluations, round(self.wall_seconds, 3), hamming, spread,
                                config.fitness.seconds, **self.ga.columns())
        self.history.append(stats)
        self._lineage.append((self.ga.generation, {"fitness": self.ga.fitness.copy(),
                                                   **self.ga.lineage.arrays()}))
        if self.out is not None:
            self._unsaved.append((history_line(stats, self._columns).encode(), self._record()))
            self.save()
        return stats

    def run(self, progress: Progress | None = None,
            on_generation: Callable[[GenerationStats], None] | None = None) -> None:
        while not self.finished:
            stats = self.step(progress)
            if on_generation:
                on_generation(stats)

    def _apply_favourites(self) -> None:
        coming = self.ga.generation + 1
        favourites = self._pending_favourites
        if favourites is not None and self.out is not None:
            line = json.dumps({"generation": coming, "favourites": favourites}) + "\n"
            AppendFile(self.out / "steering.jsonl").append(line.encode())
        elif favourites is None and self.out is not None:
            favourites = read_steering(self.out / "steering.jsonl").get(coming)
        self._pending_favourites = None
        if favourites:
            self.ga.favour(favourites)

    # --- reading the record ---------------------------------------------------------------
    def population(self) -> Population:
        ga = self.ga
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
    def best_yaml(self) -> str | None:
        best = self.ga.best
        if best is None:
            return None
        extra: Evaluation = best.extra
        result = {"fitness": best.fitness, "distance": extra.distance, "energy": extra.energy,
                  "generation": best.generation, "seed": self.best_config.ga.seed}
        return SavedGenome(best.genome, self.best_config, result).to_yaml()

    def _record(self) -> bytes:
        ga = self.ga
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
            files = [(self.out / name, data) for name, data in self.ga.files().items()]
            text = self.best_yaml()
            if text is not None:
                files.insert(0, (self.out / "best.yaml", text.encode()))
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
        ga = self.ga
        best = ga.best
        meta = {
            "format": CHECKPOINT_FORMAT, "version": __version__,
            "config": self.config.to_yaml(), "best_config": self.best_config.to_yaml(),
            "rng": ga.rng.bit_generator.state, "generation": ga.generation,
            "evaluations": self.evaluations, "wall_seconds": self.wall_seconds,
            "history_bytes": history_bytes, "journal_bytes": journal_bytes,
            "best": None if best is None else {
                "fitness": best.fitness, "generation": best.generation,
                "distance": best.extra.distance, "energy": best.extra.energy},
        }
        arrays: dict[str, Any] = dict(meta=np.array(json.dumps(meta)), **ga.state_arrays())
        if best is not None:
            arrays.update(best_weights=best.genome.weights, best_states=best.genome.initial_state)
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
        if meta.get("version") != __version__:
            raise RunError(f"{out} was written by creepture-lab {meta.get('version')}; this is "
                           f"{__version__}: start a new run")
        config = LabConfig.from_yaml(meta["config"])
        on_disk = LabConfig.from_yaml(read_text(out / "config.yaml", "config", ConfigError))
        if on_disk != config:
            raise RunError(f"{out}/config.yaml differs from the config its checkpoint was "
                           "written under: refusing to mix runs")
        run = cls(config, evaluator, out, _resuming=True)
        run.best_config = LabConfig.from_yaml(meta["best_config"])
        run.evaluations, run.wall_seconds = meta["evaluations"], meta["wall_seconds"]
        # What was appended after the checkpoint (a crash in between) is not part of the run.
        AppendFile(out / "history.csv").cut(meta["history_bytes"])
        AppendFile(out / "generations.bin").cut(meta["journal_bytes"])
        run.history = read_history(out / "history.csv")
        for record in read_records(out / "generations.bin"):
            run._lineage.append((int(record["generation"]),
                                 {k: record[k] for k in _LINEAGE_KEYS}))
        ga = run.ga
        ga.rng.bit_generator.state = meta["rng"]
        ga.generation = meta["generation"]
        ga.load_state(arrays)
        if meta["best"] is not None:
            b = meta["best"]
            ga.best = Best(Genome(arrays["best_weights"], arrays["best_states"]), b["fitness"],
                           Evaluation(b["fitness"], b["distance"], b["energy"]), b["generation"])
        for stale in out.glob(".*.tmp"):  # a write that a crash interrupted
            stale.unlink(missing_ok=True)
        files = [(out / name, data) for name, data in ga.files().items()]
        text = run.best_yaml()
        if text is not None:  # best.yaml (and the archive) as of the checkpoint
            files.insert(0, (out / "best.yaml", text.encode()))
        if files:
            write_group(files)
        return run
