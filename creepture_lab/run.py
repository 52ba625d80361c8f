"""A GA run: the loop that asks the GA, evaluates, tells, and keeps the run directory current.

Run directory, every file rewritten atomically after every generation:

    config.yaml      the config in force
    history.csv      one row per generation (HISTORY_COLUMNS)
    best.yaml        the best genome so far, in the genome file format
    checkpoint.npz   everything needed to continue: population, cached fitness, RNG state,
                     generation, best, history, each generation's best genome. Written
                     last, so it is the source of truth.
"""

from __future__ import annotations

import io
import json
import math
import time
from collections.abc import Callable
from dataclasses import astuple, dataclass, fields
from pathlib import Path

import numpy as np

from . import __version__
from .config import LabConfig
from .errors import ConfigError, RunError
from .evaluation import Evaluator, Progress
from .ga import Best, GeneticAlgorithm
from .genome import Genome, SavedGenome
from .simulation import Evaluation
from .yamlio import read_text, write_atomic

CHECKPOINT_FORMAT = "creepture-checkpoint/1"


@dataclass(frozen=True)
class GenerationStats:
    """One row of history.csv. ``evaluations`` and ``wall_seconds`` are cumulative over the
    run (time spent evaluating, pauses excluded)."""

    generation: int
    best_fitness: float
    mean_fitness: float
    worst_fitness: float
    best_distance: float
    evaluations: int
    wall_seconds: float


HISTORY_COLUMNS = tuple(f.name for f in fields(GenerationStats))


def history_csv(rows: list[GenerationStats]) -> str:
    out = io.StringIO()
    out.write(",".join(HISTORY_COLUMNS) + "\n")
    for row in rows:
        out.write(",".join(repr(v) for v in astuple(row)) + "\n")
    return out.getvalue()


def population_stats(fitness: np.ndarray, extras: list[Evaluation | None]) -> tuple[float, ...]:
    """(best, mean, worst, best's distance) over the valid members of a sorted population."""
    valid = fitness[np.isfinite(fitness)]
    if valid.size == 0:
        return (-math.inf, -math.inf, -math.inf, math.nan)
    best_extra = extras[0]
    return (float(valid[0]), float(valid.mean()), float(valid[-1]),
            best_extra.distance if best_extra is not None else math.nan)


class Evolution:
    """One GA run under a config, evaluated by an evaluator, optionally kept in a directory."""

    def __init__(self, config: LabConfig, evaluator: Evaluator,
                 out: str | Path | None = None) -> None:
        self.config = config
        self.evaluator = evaluator
        self.ga = GeneticAlgorithm(config)
        self.history: list[GenerationStats] = []
        self.generation_bests: list[Genome] = []  # each generation's best, for playback
        self.evaluations = 0
        self.wall_seconds = 0.0
        self.best_config = config
        self.out = Path(out) if out is not None else None
        if self.out is not None:
            try:
                self.out.mkdir(parents=True, exist_ok=True)
            except OSError as exc:
                raise RunError(f"cannot create run directory {self.out}: {exc.strerror}") \
                    from None
            write_atomic(self.out / "config.yaml", config.to_yaml())

    @property
    def generation(self) -> int:
        return self.ga.generation

    @property
    def finished(self) -> bool:
        return self.ga.generation >= self.config.ga.generations

    @property
    def best(self) -> Best | None:
        return self.ga.best

    def set_config(self, config: LabConfig) -> None:
        """New settings from the next generation (see GeneticAlgorithm.set_config)."""
        self.ga.set_config(config)
        self.config = config
        if self.out is not None:
            write_atomic(self.out / "config.yaml", config.to_yaml())

    def step(self, progress: Progress | None = None) -> GenerationStats:
        """Run one generation and record it."""
        start = time.perf_counter()
        genomes = self.ga.ask()
        config = self.ga.evaluation_config
        results = self.evaluator.evaluate(genomes, config, progress)
        previous_best = self.ga.best
        self.ga.tell([r.fitness for r in results], results)
        if self.ga.best is not previous_best:
            self.best_config = config
        self.evaluations += len(genomes)
        self.generation_bests.append(Genome(self.ga.weights[0].copy(), self.ga.states[0].copy()))
        self.wall_seconds += time.perf_counter() - start
        best, mean, worst, distance = population_stats(self.ga.fitness, self.ga.extras)
        stats = GenerationStats(self.ga.generation, best, mean, worst, distance,
                                self.evaluations, round(self.wall_seconds, 3))
        self.history.append(stats)
        if self.out is not None:
            self.save()
        return stats

    def run(self, progress: Progress | None = None,
            on_generation: Callable[[GenerationStats], None] | None = None) -> None:
        while not self.finished:
            stats = self.step(progress)
            if on_generation:
                on_generation(stats)

    # --- files ---------------------------------------------------------------------------
    def best_yaml(self) -> str | None:
        best = self.ga.best
        if best is None:
            return None
        extra: Evaluation = best.extra
        result = {"fitness": best.fitness, "distance": extra.distance, "energy": extra.energy,
                  "generation": best.generation, "seed": self.best_config.ga.seed}
        return SavedGenome(best.genome, self.best_config, result).to_yaml()

    def save(self) -> None:
        assert self.out is not None
        write_atomic(self.out / "history.csv", history_csv(self.history))
        text = self.best_yaml()
        if text is not None:
            write_atomic(self.out / "best.yaml", text)
        write_atomic(self.out / "checkpoint.npz", self._checkpoint())

    def _checkpoint(self) -> bytes:
        ga = self.ga
        extras = [e if e is not None else Evaluation(-math.inf, math.nan, math.nan, False)
                  for e in ga.extras]
        best = ga.best
        meta = {
            "format": CHECKPOINT_FORMAT, "version": __version__,
            "config": self.config.to_yaml(), "best_config": self.best_config.to_yaml(),
            "rng": ga.rng.bit_generator.state, "generation": ga.generation,
            "evaluations": self.evaluations, "wall_seconds": self.wall_seconds,
            "best": None if best is None else {
                "fitness": best.fitness, "generation": best.generation,
                "distance": best.extra.distance, "energy": best.extra.energy},
        }
        arrays = dict(
            meta=np.array(json.dumps(meta)),
            weights=ga.weights, states=ga.states, fitness=ga.fitness, cached=ga.cached,
            distance=np.array([e.distance for e in extras]),
            energy=np.array([e.energy for e in extras]),
            valid=np.array([e.valid for e in extras]),
            history=np.array([astuple(r) for r in self.history], dtype=np.float64).reshape(
                -1, len(HISTORY_COLUMNS)),
        )
        if best is not None:
            arrays.update(best_weights=best.genome.weights, best_states=best.genome.initial_state)
        if self.generation_bests:
            arrays.update(
                generation_best_weights=np.stack([g.weights for g in self.generation_bests]),
                generation_best_states=np.stack([g.initial_state for g in self.generation_bests]))
        buf = io.BytesIO()
        np.savez(buf, **arrays)  # type: ignore[arg-type]
        return buf.getvalue()

    @classmethod
    def resume(cls, out: str | Path, evaluator: Evaluator) -> Evolution:
        """Continue the run in ``out`` from its last complete generation."""
        out = Path(out)
        path = out / "checkpoint.npz"
        if not path.exists():
            raise RunError(f"{out} has no checkpoint.npz: nothing to resume")
        try:
            with np.load(io.BytesIO(read_text(path, "checkpoint", RunError)),
                         allow_pickle=False) as data:
                arrays = {k: data[k] for k in data.files}
            meta = json.loads(str(arrays["meta"]))
        except (OSError, ValueError, KeyError) as exc:
            raise RunError(f"{path} is not a readable checkpoint ({exc})") from None
        if meta.get("format") != CHECKPOINT_FORMAT:
            raise RunError(f"{path} is not a {CHECKPOINT_FORMAT} checkpoint")
        if meta.get("version") != __version__:
            raise RunError(f"{out} was written by creepture-lab {meta.get('version')}; this is "
                           f"{__version__}: start a new run")
        config = LabConfig.from_yaml(meta["config"])
        on_disk = LabConfig.from_yaml(read_text(out / "config.yaml", "config", ConfigError))
        if on_disk != config:
            raise RunError(f"{out}/config.yaml differs from the config its checkpoint was "
                           "written under: refusing to mix runs")
        run = cls.__new__(cls)
        run.config, run.evaluator, run.out = config, evaluator, out
        run.best_config = LabConfig.from_yaml(meta["best_config"])
        run.evaluations, run.wall_seconds = meta["evaluations"], meta["wall_seconds"]
        run.history = [GenerationStats(int(r[0]), float(r[1]), float(r[2]), float(r[3]),
                                       float(r[4]), int(r[5]), float(r[6]))
                       for r in arrays["history"]]
        run.generation_bests = [Genome(w, s) for w, s in zip(
            arrays.get("generation_best_weights", ()), arrays.get("generation_best_states", ()))]
        ga = GeneticAlgorithm(config)
        ga.rng.bit_generator.state = meta["rng"]
        ga.generation = meta["generation"]
        ga.weights, ga.states = arrays["weights"], arrays["states"]
        ga.fitness, ga.cached = arrays["fitness"], arrays["cached"]
        ga.extras = [Evaluation(f, d, e, bool(v)) for f, d, e, v in zip(
            ga.fitness.tolist(), arrays["distance"].tolist(), arrays["energy"].tolist(),
            arrays["valid"].tolist())]
        if meta["best"] is not None:
            b = meta["best"]
            ga.best = Best(Genome(arrays["best_weights"], arrays["best_states"]), b["fitness"],
                           Evaluation(b["fitness"], b["distance"], b["energy"]), b["generation"])
        run.ga = ga
        for stale in out.glob(".*.tmp"):  # a write that a crash interrupted
            stale.unlink(missing_ok=True)
        run.save()  # history.csv and best.yaml as of the checkpoint
        return run
