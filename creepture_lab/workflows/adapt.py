"""Recovery from damage by map-guided trial and error (Cully, Clune, Tarapore and Mouret,
"Robots that can adapt like animals", Nature 521, 2015: M-BOA).

A repertoire (a MAP-Elites archive) holds, for each kind of gait (a cell, at its behaviour
descriptor x), the best controller found on the whole body, and its fitness P(x). On a
damaged body the real fitness f(x) differs, but gaits that behave alike tend to suffer
alike. So the search models f with a Gaussian process whose prior mean is the map,

    mu(x) = P(x) + k(x)^T (K + s^2 I)^-1 (y - P(X)),   sigma^2(x) = k(x, x) - k(x)^T (...) k(x),

over the trials so far (X, y), with a Matern 5/2 kernel of length scale rho on descriptors
scaled to [0, 1]; it tries next the untried cell that maximises mu + kappa sigma (an upper
confidence bound), and stops once a trial reaches alpha times the best prediction left
(the paper: alpha = 0.9, kappa = 0.05, rho = 0.4, s^2 = 0.001; fitness is divided by the
map's best so that the kernel's unit variance fits it), or after ``max_trials``.

This lab's defaults are kappa and s^2 as the paper's, alpha = 1 (stop only once a trial is
as good as every prediction left) and rho = 0.4 cells of the grid: paired pilots on two
sets of maps and 18 damage cases each chose them (docs/notebook.md, issue 25); the paper's
0.9 and 1.6 cells (its rho on its grid of 5) stopped after 5 trials where more paid.

The GP is scikit-learn's (the ``[qd]`` extra), with its hyperparameters fixed. The trials
themselves are a callback, so the search is the same on a simulated body, a test's function
or, in principle, a robot.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, NamedTuple, Protocol

import numpy as np

from ..errors import CreeptureError
from ..model.config import LabConfig
from ..model.genome import Genome
from ..model.simulation import Evaluation
from ..runs.evaluation import Evaluator, LocalEvaluator
from ..runs.lifecycle import check_stop

PAPER_ALPHA, KAPPA, LENGTH_SCALE, NOISE = 0.9, 0.05, 0.4, 1e-3  # the paper's
# The paper's rho = 0.4 was on a grid of 5 values per descriptor (cells 0.25 apart): 1.6 cells.
PAPER_CELLS_PER_LENGTH = 1.6
# This lab's defaults, from the pilots (module docstring): a repertoire's length scale is set
# in cells, so that one trial informs the cells next to it, not the whole of a finer map.
ALPHA = 1.0
CELLS_PER_LENGTH = 0.4


class AdaptDefaults(NamedTuple):
    """adapt's defaults (piloted, docs/notebook.md) beside Cully et al.'s."""

    alpha: float                   # stop once a trial reaches alpha x the best prediction
    cells_per_length: float        # the GP's length scale, in cells of the grid
    paper_alpha: float
    paper_cells_per_length: float


ADAPT_DEFAULTS = AdaptDefaults(ALPHA, CELLS_PER_LENGTH, PAPER_ALPHA, PAPER_CELLS_PER_LENGTH)


@dataclass(frozen=True)
class Attempt:
    cell: int            # index into the repertoire's filled cells
    fitness: float       # what the damaged body made of it
    predicted: float     # mu at that cell before the trial (in fitness units)


@dataclass(frozen=True)
class Adaptation:
    trials: tuple[Attempt, ...]
    best: Attempt          # the best trial
    reason: str          # why it stopped

    @property
    def count(self) -> int:
        return len(self.trials)


def _gaussian_process(length_scale: float, noise: float) -> Any:
    """scikit-learn's GP with the kernel and noise fixed (no hyperparameter fit)."""
    try:
        from sklearn.gaussian_process import GaussianProcessRegressor
        from sklearn.gaussian_process.kernels import Matern
    except ImportError:
        raise CreeptureError("adapt needs scikit-learn: pip install 'creepture-lab[qd]'") \
            from None
    kernel = Matern(length_scale=length_scale, length_scale_bounds="fixed", nu=2.5)
    return GaussianProcessRegressor(kernel=kernel, alpha=noise, optimizer=None)


def map_guided(descriptors: np.ndarray, prior: np.ndarray, trial: Callable[[int], float], *,
               alpha: float = ALPHA, kappa: float = KAPPA, length_scale: float = LENGTH_SCALE,
               noise: float = NOISE, max_trials: int = 20,
               on_trial: Callable[[Attempt], None] | None = None) -> Adaptation:
    """M-BOA over the cells (descriptors (n, d) in [0, 1], prior fitness (n,)): each trial
    calls ``trial(cell)`` for the damaged body's fitness."""
    gp = _gaussian_process(length_scale, noise)
    x = np.asarray(descriptors, dtype=float)
    p = np.asarray(prior, dtype=float)
    if x.ndim != 2 or len(x) != len(p) or not len(p):
        raise CreeptureError("adapt: the repertoire has no filled cell to try")
    unit = max(float(np.max(np.abs(p))), 1e-12)  # fitness in units of the map's best
    mu, sigma = p / unit, np.ones(len(p))
    tried: list[int] = []
    trials: list[Attempt] = []
    reason = f"{max_trials} trials"
    while len(trials) < max_trials:
        check_stop()  # a stop's safe point, trial by trial (and in the evaluator's)
        score = mu + kappa * sigma
        score[tried] = -np.inf  # a trial is deterministic here: never the same cell twice
        if not np.isfinite(score).any():
            reason = "every cell tried"
            break
        cell = int(np.argmax(score))
        t = Attempt(cell, float(trial(cell)), float(mu[cell] * unit))
        trials.append(t)
        tried.append(cell)
        if on_trial is not None:
            on_trial(t)
        observed = np.array([tr.fitness for tr in trials]) / unit
        gp.fit(x[tried], observed - p[tried] / unit)
        residual, sigma = gp.predict(x, return_std=True)
        mu = p / unit + residual
        best = max(trials, key=lambda tr: tr.fitness)
        if best.fitness / unit >= alpha * float(np.max(mu)):
            reason = f"a trial reached {alpha:g} of the best prediction"
            break
    return Adaptation(tuple(trials), max(trials, key=lambda tr: tr.fitness), reason)


def exhaustive(cells: int, trial: Callable[[int], float]) -> Adaptation:
    """The baseline: try every cell, keep the best."""
    if cells < 1:
        raise CreeptureError("adapt: the repertoire has no filled cell to try")
    trials = tuple(Attempt(c, float(trial(c)), float("nan")) for c in range(cells))
    return Adaptation(trials, max(trials, key=lambda tr: tr.fitness), "every cell tried")


class Map(Protocol):
    """What ``recover`` reads of a repertoire (``Repertoire`` is one)."""

    @property
    def config(self) -> LabConfig: ...

    @property
    def cells(self) -> np.ndarray: ...

    @property
    def dims(self) -> tuple[int, int]: ...

    @property
    def fitness(self) -> np.ndarray: ...

    @property
    def measures(self) -> np.ndarray: ...

    def genome(self, cell: tuple[int, int]) -> Genome: ...


@dataclass(frozen=True)
class Recovery:
    """What ``recover`` found on the damaged body: the search's trials (cells are rows of
    the repertoire), and the damaged body's evaluation of each cell tried."""

    damage: str
    config: LabConfig                 # the repertoire's config, damaged
    search: Adaptation
    evaluations: dict[int, Evaluation]

    @property
    def best(self) -> Evaluation:
        return self.evaluations[self.search.best.cell]


def recover(repertoire: Map, damage: str, evaluator: Evaluator | None = None, *,
            every_elite: bool = False, max_trials: int = 20, alpha: float = ALPHA,
            kappa: float = KAPPA, length_scale: float | None = None,
            on_trial: Callable[[Attempt, Evaluation], None] | None = None) -> Recovery:
    """Search ``repertoire`` for a gait for the body ``damage`` (body.damage's spec) names:
    map-guided (M-BOA, over the grid's two descriptors; ``length_scale`` by default
    ``CELLS_PER_LENGTH`` cells of the grid), or with ``every_elite`` the baseline, every
    elite tried (in one batch)."""
    if length_scale is None:
        length_scale = CELLS_PER_LENGTH / float(np.mean(repertoire.dims))
    config = repertoire.config.with_value("body.damage", damage)
    rows = len(repertoire.fitness)
    if not rows:
        raise CreeptureError("adapt: the repertoire has no filled cell to try")
    evaluator = evaluator or LocalEvaluator()
    genomes = [repertoire.genome((int(i), int(j))) for i, j in repertoire.cells]
    seen: dict[int, Evaluation] = {}
    prior = np.asarray(repertoire.fitness, dtype=float)
    # a gait that blows up scores below the map's worst, finite (the GP needs a number)
    broken = float(prior.min() - (prior.max() - prior.min()) - 1.0)
    if every_elite:
        for row, ev in enumerate(evaluator.evaluate(genomes, config)):
            seen[row] = ev

    def trial(row: int) -> float:
        if row not in seen:
            seen[row] = evaluator.evaluate([genomes[row]], config)[0]
        ev = seen[row]
        return ev.fitness if ev.valid and math.isfinite(ev.fitness) else broken

    def report(t: Attempt) -> None:
        if on_trial is not None:
            on_trial(t, seen[t.cell])

    if every_elite:
        found = exhaustive(rows, trial)
        for t in found.trials:
            report(t)
    else:
        found = map_guided(repertoire.measures, repertoire.fitness, trial, alpha=alpha,
                           kappa=kappa, length_scale=length_scale, max_trials=max_trials,
                           on_trial=report)
    return Recovery(config.body.damage, config, found,
                    {t.cell: seen[t.cell] for t in found.trials})
