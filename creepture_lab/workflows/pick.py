"""The sturdiest of a run's last genomes (issue 35, docs/numerics.md): a closing step after
a search. The run's champion and its last population's best distinct genomes each walk
under ``copies`` fresh jittered copies (``Genome.jittered`` with a seed no generation
used); each is scored by the robust fitness over them (the ``fitness.jitter_quantile`` of
its own walk and the copies', the worst by default) and the best of those scores is
picked.

The champion is the best score a search saw, so it is the genome that was luckiest with
its copies (or with the last bit); scoring the final candidates again on copies none of
them met picks the one whose gait holds. The picked genome's file records the scoring
config (``fitness.jitters`` = copies, ``fitness.jitter_seed`` = the pick's seed), so it
replays to its score."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import ConfigError
from ..model.config import LabConfig
from ..model.genome import Genome, SavedGenome
from ..model.numerics import machine
from ..model.simulation import Evaluation
from ..model.yamlio import write_atomic
from ..runs.evaluation import Evaluator
from ..runs.run import last_population
from ..runs.rundir import RunLock

PICK_FILE = "picked.yaml"


@dataclass(frozen=True)
class PickDefaults:
    """``pick``'s defaults: the final-selection pilot's settings."""

    candidates: int = 30  # the GA's elites under the paper's Table 2
    copies: int = 20      # the pilot's (docs/results/portable/pilot-robust/final_selection.py)
    seed: int = 1         # 0 would draw the copies replay --jitter measures with


PICK_DEFAULTS = PickDefaults()


@dataclass(frozen=True)
class Candidate:
    """One genome the pick scored: where it came from, its score in the run, and now."""

    genome: Genome
    source: str          # "champion" or "rank N" of the last population (1 = its best)
    run_fitness: float   # as the run scored it
    evaluation: Evaluation  # under the pick's copies


@dataclass(frozen=True)
class Pick:
    """The candidates in order (the champion first), the one picked, and the config that
    scored them."""

    candidates: list[Candidate]
    chosen: int
    config: LabConfig
    generation: int

    @property
    def picked(self) -> Candidate:
        return self.candidates[self.chosen]

    def saved(self) -> SavedGenome:
        """The picked genome's file: its score under the pick's config, which it names."""
        ev = self.picked.evaluation
        return SavedGenome(self.picked.genome, self.config,
                           {"fitness": ev.fitness, "distance": ev.distance,
                            "energy": ev.energy, "generation": self.generation,
                            "seed": self.config.ga.seed}, machine=machine())


def pick_config(config: LabConfig, copies: int = PICK_DEFAULTS.copies,
                seed: int = PICK_DEFAULTS.seed) -> LabConfig:
    """The run's fitness scored as the worst (``jitter_quantile``) over ``copies`` fixed
    copies drawn with ``seed``."""
    return config.with_overrides({"fitness.jitters": copies, "fitness.jitter_seed": seed,
                                  "fitness.jitter_draw": "fixed"})


def pick_sturdiest(run: str | Path, evaluator: Evaluator,
                   candidates: int = PICK_DEFAULTS.candidates,
                   copies: int = PICK_DEFAULTS.copies, seed: int = PICK_DEFAULTS.seed) -> Pick:
    """Score the run's champion and the ``candidates`` best distinct genomes of its last
    population (a checkpoint of a GA, CMA-ES or HybrID run on direct genes) under ``copies``
    jittered copies drawn with ``seed``; pick the best score (the earlier candidate on a
    tie)."""
    run = Path(run)
    if copies < 1 or candidates < 1:
        raise ConfigError("pick needs at least one candidate and one copy")
    last = last_population(run)
    champion = last.champion
    order = np.argsort(-np.nan_to_num(last.fitness, nan=-np.inf), kind="stable")
    pool = [(champion.genome, "champion", champion.fitness)] if champion else []
    wanted = len(pool) + candidates
    for place, rank in enumerate(order):  # elites and their unchanged children repeat
        genome = Genome(last.weights[rank], last.states[rank])
        if len(pool) == wanted:
            break
        if np.isfinite(last.fitness[rank]) and not any(genome == g for g, _, _ in pool):
            pool.append((genome, f"rank {place + 1}", float(last.fitness[rank])))
    config = pick_config(last.config, copies, seed)
    results = evaluator.evaluate([g for g, _, _ in pool], config)
    scores = np.array([ev.fitness for ev in results])
    return Pick([Candidate(*c, ev) for c, ev in zip(pool, results)], int(np.argmax(scores)),
                config, last.generation)


def save_pick(pick: Pick, run: str | Path, out: str | Path | None = None) -> Path:
    """Write the picked genome (to ``run``/picked.yaml unless ``out``), refused while a
    run writes the directory."""
    run = Path(run)
    path = Path(out) if out is not None else run / PICK_FILE
    lock = RunLock(run)
    lock.acquire()
    try:
        write_atomic(path, pick.saved().to_yaml())
    finally:
        lock.release()
    return path
