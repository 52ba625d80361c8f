"""CMA-ES (Hansen and Ostermeier 2001) with margin (Hamano et al., GECCO 2022) for the
ternary weights, from the ``cmaes`` package, behind the lab's ask/tell interface.

The genes are the genome flattened, weights then initial states, each in [-1, 1]. The
weights are discrete with step 1 (so in {-1, 0, 1}): the margin keeps each one's
marginal probability of leaving its value from vanishing, which a plain CMA-ES with
rounding lets happen. The states are continuous, put on the ``ga.state_grid`` (1e-6 when
it is 0) after sampling: the distribution's own linear algebra (BLAS, LAPACK) differs in
the last bits between machines, the grid keeps those bits out of the genome. The first
mean is a random genome drawn as the GA draws one, from ``ga.seed``, or the genome the run
starts from (``evolve --from``).

Restarts (``search.restart``): a distribution stalls when it has found no better genome
for ``search.stall_generations`` generations, by default 10 + 30 n / lambda (the length of
CMA-ES' own tolfun history; with margin that test never fires, as the sampled weights keep
the values apart), or when cmaes says stop. ``random`` then starts a new distribution at a
random genome, ``best`` at the run's best; both with step ``search.sigma`` and the same
population (so a generation keeps its size and the budget its generations). ``none`` (the
default) goes on with it.

The pilot that chose this library over pycma's integer handling: docs/notebook.md,
issue 34. A population is the last generation asked, best first; it has no elites and no
favourites."""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import ConfigError, RunError
from ..model.config import LabConfig
from ..model.genome import Genome
from .ga import (
    Best,
    Lineage,
    population_arrays,
    population_extras,
    random_states,
    random_weights,
)

if TYPE_CHECKING:  # cmaes imports scipy.stats: 1.5 s at every CLI start and worker spawn
    from cmaes import CMAwM

CONTINUOUS_GRID = 1e-6  # the states' grid when ga.state_grid is 0
WORST = 1e12  # what CMA-ES minimises for an invalid evaluation (it needs a finite value)


def default_population(genes: int) -> int:
    """CMA-ES' default lambda, 4 + floor(3 ln n)."""
    return 4 + int(3 * math.log(genes))


def on_grid(genes: np.ndarray, nw: int, state_grid: float) -> tuple[np.ndarray, np.ndarray]:
    """Rows of genes (``nw`` weights, then states) as a genome's: the weights rounded to
    {-1, 0, 1} (int8), the states put on ``state_grid`` (CONTINUOUS_GRID when it is 0)."""
    weights = np.clip(np.rint(genes[:, :nw]), -1, 1).astype(np.int8)
    steps = max(1, round(1.0 / (state_grid or CONTINUOUS_GRID)))
    # k / steps, as the GA's grid (ga.random_states)
    return weights, np.clip(np.rint(genes[:, nw:] * steps) / steps, -1.0, 1.0)


def margin_cma(mean: np.ndarray, nw: int, sigma: float, population: int,
               seed: int) -> CMAwM:
    """CMA-ES with margin over genes in [-1, 1], the first ``nw`` of them steps of 1."""
    from cmaes import CMAwM
    genes = len(mean)
    return CMAwM(mean=mean, sigma=sigma, bounds=np.tile([-1.0, 1.0], (genes, 1)),
                 steps=np.r_[np.ones(nw), np.zeros(genes - nw)],
                 population_size=population, seed=seed)


def _genes_of(genome: Genome) -> np.ndarray:
    """A genome as CMA-ES' genes: its weights, then its initial states."""
    return np.concatenate([genome.weights.ravel().astype(float), genome.initial_state.ravel()])


class CMAES:
    """``search.algorithm: cma-es``; see the module docstring."""

    def __init__(self, config: LabConfig, start: Genome | None = None,
                 rng: np.random.Generator | None = None) -> None:
        self.config = config
        self.evaluation_config = config
        # its own from ga.seed, or a run's (HybrID's direct genes after the wave genes)
        self.rng = np.random.default_rng(config.ga.seed) if rng is None else rng
        self.generation = 0
        num = config.num
        self._nw = num * num
        genes = self._nw + 4 * num
        self.population_size = config.search.cma_population or default_population(genes)
        mean = self._random_mean()  # drawn even when fine-tuning: the seed's stream stays
        if start is not None:  # fine-tuning: the first mean is the given genome
            mean = _genes_of(start)
        self._cma = margin_cma(mean, self._nw, config.search.sigma, self.population_size,
                               int(self.rng.integers(0, 2**31)))
        self.restarts = 0
        self._stall = 0  # generations since the distribution's own best improved
        self._distribution_best = -np.inf
        self._stall_limit = (config.search.stall_generations
                             or 10 + math.ceil(30 * genes / self.population_size))
        self.weights = np.zeros((0, num, num), dtype=np.int8)
        self.states = np.zeros((0, num, 4))
        self.fitness = np.zeros(0)
        self.extras: list[Any] = []
        self.lineage = Lineage.fresh(0)
        self.best: Best | None = None
        self._asked: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None

    # --- settings and steering ------------------------------------------------------------
    def set_config(self, config: LabConfig) -> None:
        """New settings from the next ``ask``; what shapes the distribution (segments,
        seed, sigma, population, restarts) needs a new run, new evaluation settings drop the
        best."""
        for key in ("body.segments", "ga.seed", "search.sigma", "search.cma_population",
                    "search.restart", "search.stall_generations"):
            if config.value(key) != self.config.value(key):
                raise ConfigError(f"{key} takes effect on a new run (Reset)")
        if config.evaluation_key() != self.config.evaluation_key():
            self.best = None  # measured differently: not comparable
        self.config = self.evaluation_config = config

    def favour(self, ranks: Iterable[int]) -> None:
        if list(ranks):
            raise ConfigError("favourites steer the GA; a CMA-ES run has none")

    @property
    def elite_count(self) -> int:
        return 0

    # --- ask / tell ----------------------------------------------------------------------
    def ask(self) -> list[Genome]:
        """The next generation's genomes; asking twice without telling returns the same."""
        if self._asked is None:
            pairs = [self._cma.ask() for _ in range(self.population_size)]
            raw = np.array([p[1] for p in pairs])
            encoded = np.array([p[0] for p in pairs])
            weights, states = self._genomes(encoded)
            self._asked = (raw, weights, states)
        _, weights, states = self._asked
        return [Genome(w, s) for w, s in zip(weights, states)]

    def _genomes(self, genes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        num, n = self.config.num, len(genes)
        weights, states = on_grid(genes, self._nw, self.config.ga.state_grid)
        return weights.reshape(n, num, num), states.reshape(n, num, 4)

    def tell(self, fitness: Sequence[float], extras: Sequence[Any] | None = None) -> None:
        if self._asked is None:
            raise RuntimeError("tell() without ask()")
        raw, weights, states = self._asked
        values = np.asarray(fitness, dtype=np.float64)
        if values.shape != (len(raw),):
            raise ValueError(f"expected {len(raw)} fitness values, got {values.size}")
        values = np.where(np.isnan(values), -np.inf, values)
        loss = np.where(np.isfinite(values), -values, WORST)  # CMA-ES minimises
        self._cma.tell(list(zip(raw, loss.tolist())))
        self._asked = None
        order = np.argsort(-values, kind="stable")
        self.weights, self.states, self.fitness = weights[order], states[order], values[order]
        extras = list(extras) if extras is not None else [None] * len(values)
        self.extras = [extras[i] for i in order.tolist()]
        self.lineage = Lineage.fresh(len(values))
        self.generation += 1
        if self.best is None or self.fitness[0] > self.best.fitness:
            self.best = Best(Genome(self.weights[0].copy(), self.states[0].copy()),
                             float(self.fitness[0]), self.extras[0], self.generation)
        if self.config.search.restart != "none":
            self._restart_if_stalled(float(self.fitness[0]))

    def _restart_if_stalled(self, best: float) -> None:
        if best > self._distribution_best:
            self._distribution_best, self._stall = best, 0
        else:
            self._stall += 1
        if self._stall < self._stall_limit and not self._cma.should_stop():
            return
        if self.config.search.restart == "best" and self.best is not None:
            mean = _genes_of(self.best.genome)
        else:  # random, or no best measured under today's settings
            mean = self._random_mean()
        self._cma = margin_cma(mean, self._nw, self.config.search.sigma, self.population_size,
                               int(self.rng.integers(0, 2**31)))
        self.restarts += 1
        self._stall, self._distribution_best = 0, -np.inf

    def _random_mean(self) -> np.ndarray:
        """A random genome's genes, drawn as the GA draws one."""
        return np.concatenate([
            random_weights(self.rng, self.config, 1).ravel().astype(float),
            random_states(self.rng, self.config.ga, (4 * self.config.num,))])

    # --- what a run records --------------------------------------------------------------
    def columns(self) -> dict[str, float]:
        return {}

    def files(self) -> dict[str, bytes]:
        return {}

    def state_arrays(self) -> dict[str, np.ndarray]:
        """The distribution (``cma_*``) and the last population, for the checkpoint."""
        return dict(**distribution_arrays(self._cma),
                    **population_arrays(self.weights, self.states, self.fitness, self.extras),
                    restart_state=np.array([self.restarts, self._stall,  # restarts so far
                                            self._distribution_best]))

    def load_state(self, arrays: dict[str, np.ndarray]) -> None:
        load_distribution(self._cma, arrays)
        self.weights, self.states = arrays["weights"], arrays["states"]
        self.fitness = arrays["fitness"]
        self.extras = population_extras(arrays)
        self.lineage = Lineage.fresh(len(self.fitness))
        if "restart_state" in arrays:  # checkpoints from before restarts have none
            restarts, stall, best = arrays["restart_state"].tolist()
            self.restarts, self._stall, self._distribution_best = int(restarts), int(stall), best


# The distribution in a checkpoint: plain arrays and a JSON of its numbers (no pickle, which
# a checkpoint never holds). Its attributes as they are: the library's own pickling stores
# only C's upper triangle (C is not exactly symmetric after an update) and leaves out the
# generator, so a run resumed from it would not be the uninterrupted one.
def distribution_arrays(cma: Any, prefix: str = "cma_") -> dict[str, np.ndarray]:
    arrays: dict[str, np.ndarray] = {}
    numbers: dict[str, dict[str, Any]] = {}
    outer = {k: v for k, v in vars(cma).items() if k != "_cma"}
    inner = {k: v for k, v in vars(cma._cma).items() if k != "_rng"}
    for part, state in (("outer", outer), ("inner", inner)):
        numbers[part] = {}
        for key, value in state.items():
            if isinstance(value, np.ndarray):
                arrays[f"{prefix}{part}{key}"] = value
            else:
                numbers[part][key] = value.item() if isinstance(value, np.generic) else value
    name, keys, pos, has_gauss, gauss = cma._cma._rng.get_state()
    arrays[f"{prefix}rng_keys"] = keys
    numbers["rng"] = {"name": name, "pos": pos, "has_gauss": has_gauss, "gauss": gauss}
    arrays[f"{prefix}numbers"] = np.array(json.dumps(numbers))
    return arrays


def load_distribution(cma: Any, arrays: dict[str, np.ndarray], prefix: str = "cma_") -> None:
    try:
        numbers = json.loads(str(arrays[f"{prefix}numbers"]))
        states = {part: dict(numbers[part]) for part in ("outer", "inner")}
        for name, value in arrays.items():
            for part in states:
                if name.startswith(f"{prefix}{part}"):
                    states[part][name[len(f"{prefix}{part}"):]] = value
        inner = cma._cma
        if set(states["inner"]) != set(vars(inner)) - {"_rng"}:
            raise KeyError("the cmaes version differs")
        vars(inner).update(states["inner"])
        vars(cma).update(states["outer"])
        rng = numbers["rng"]
        inner._rng.set_state((rng["name"], arrays[f"{prefix}rng_keys"], rng["pos"],
                              rng["has_gauss"], rng["gauss"]))
    except (KeyError, ValueError, TypeError) as exc:
        raise RunError(f"the checkpoint holds no CMA-ES state this version reads ({exc}); "
                       "start a new run") from None
