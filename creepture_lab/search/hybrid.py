"""HybrID (Clune et al., IEEE TEC 2011): the GA (or CMA-ES) on ``wave`` genes, then on
direct genes (``genome.switch_after``).

The wave genes, 32 at any length, get a long body to a walking gait fast and then stall;
the direct genes, (2 x segments)^2 + 8 x segments, can fine-tune each segment. For the
first ``switch_after`` generations (or until its best has not improved for
``switch_patience``) this is the wave search (``EncodedSearch``). Right after that
generation's ``tell`` the whole population, expanded to whole genomes with its fitness,
becomes a direct GA's, which breeds on from it with the same generator: nothing is
evaluated again. With ``genome.switch_from: best`` the direct GA draws a fresh random
population instead, the wave genes' best as its member 0 with its fitness known: more
diversity for the direct genes, 99 more evaluations. CMA-ES has no population to carry:
the direct CMA-ES' first mean is the wave best, either way. So a checkpoint holds the genes
before the switch and whole genomes from it, and says which (``hybrid_switched_at``)."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Iterable, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from ..model.config import LabConfig
from ..model.genome import Genome
from .cma_es import CMAES
from .encoded import EncodedSearch
from .ga import Best, GeneticAlgorithm, Lineage

if TYPE_CHECKING:
    from .interface import Search


def direct_config(config: LabConfig) -> LabConfig:
    """The config the search runs under after the switch: the run's, on direct genes (with
    CMA-ES, from the step ``genome.switch_sigma`` when it is set)."""
    sigma = config.genome.switch_sigma or config.search.sigma
    return dataclasses.replace(
        config, genome=dataclasses.replace(config.genome, encoding="direct", switch_after=0,
                                           switch_patience=0, switch_sigma=0.0),
        search=dataclasses.replace(config.search, sigma=sigma))


class HybridSearch:
    """``Search``: the wave search, then a direct one from it (module docstring)."""

    def __init__(self, config: LabConfig, make: Callable[[LabConfig, Genome | None], Search],
                 start: Genome | None = None) -> None:
        self.config = config
        self.wave = EncodedSearch(config, make, start)
        self.direct: GeneticAlgorithm | CMAES | None = None
        self.switched_at = -1  # the generation after which it switched (-1: not yet)

    @property
    def _now(self) -> Search:
        return self.direct if self.direct is not None else self.wave

    def _due(self) -> bool:
        """Whether the wave genes are done: at ``switch_after``, or sooner when their best
        has not improved for ``switch_patience`` generations."""
        wave, genome = self.wave, self.config.genome
        if wave.generation >= genome.switch_after:
            return True
        best = wave.best
        return bool(genome.switch_patience) and best is not None and \
            wave.generation - best.generation >= genome.switch_patience

    def _switch(self, at: int, resuming: bool = False) -> None:
        """The wave population, as whole genomes, becomes the direct GA's (or the direct
        CMA-ES starts at the wave best)."""
        wave = self.wave
        self.switched_at = at
        if self.config.search.algorithm == "cma-es":
            self.direct = self._direct_cma(resuming)
            return
        direct = GeneticAlgorithm(direct_config(self.config))
        direct.rng = wave.rng  # one generator for the whole run (its checkpoint holds one)
        direct.generation = wave.generation
        direct.weights, direct.states = wave.weights.copy(), wave.states.copy()
        direct.fitness, direct.extras = wave.fitness.copy(), list(wave.extras)
        direct.cached = np.ones(len(direct.fitness), dtype=bool)
        direct.draws = list(getattr(wave.inner, "draws", []))  # ga.elite_fitness worst
        direct.lineage = wave.lineage
        direct.best = wave.best
        direct.redraw = self.config.genome.switch_from == "best"
        self.direct = direct

    def _direct_cma(self, resuming: bool) -> CMAES:
        """A direct CMA-ES whose first mean is the wave best, drawn from the run's generator
        (on a resume the checkpoint then gives its distribution and the generator's state,
        which is already past these draws)."""
        wave, before = self.wave, self.wave.rng.bit_generator.state
        start = None if wave.best is None else wave.best.genome
        direct = CMAES(direct_config(self.config), start, rng=wave.rng)
        if resuming:
            wave.rng.bit_generator.state = before
        direct.generation = wave.generation
        direct.weights, direct.states = wave.weights.copy(), wave.states.copy()
        direct.fitness, direct.extras = wave.fitness.copy(), list(wave.extras)
        direct.lineage = Lineage.fresh(len(direct.fitness))
        direct.best = wave.best
        return direct

    # --- what the run reads ---------------------------------------------------------------
    @property
    def rng(self) -> np.random.Generator:
        return self._now.rng

    @property
    def generation(self) -> int:
        return self._now.generation

    @generation.setter
    def generation(self, value: int) -> None:
        self._now.generation = value

    @property
    def best(self) -> Best | None:
        return self._now.best

    @best.setter
    def best(self, best: Best | None) -> None:
        self._now.best = best

    @property
    def evaluation_config(self) -> LabConfig:
        drawn = self._now.evaluation_config  # a best's file records the run's genome section
        return dataclasses.replace(drawn, genome=self.config.genome)

    @property
    def weights(self) -> np.ndarray:
        return self._now.weights

    @property
    def states(self) -> np.ndarray:
        return self._now.states

    @property
    def fitness(self) -> np.ndarray:
        return self._now.fitness

    @property
    def extras(self) -> list[Any]:
        return self._now.extras

    @property
    def lineage(self) -> Lineage:
        return self._now.lineage

    @property
    def elite_count(self) -> int:
        return self._now.elite_count

    # --- ask / tell and the rest ----------------------------------------------------------
    def ask(self) -> list[Genome]:
        return self._now.ask()

    def tell(self, fitness: Sequence[float], extras: Sequence[Any] | None = None) -> None:
        self._now.tell(fitness, extras)
        if self.direct is None and self._due():
            self._switch(self.wave.generation)

    def set_config(self, config: LabConfig) -> None:
        self.wave.set_config(config)  # refuses a new genome section, as a wave run does
        if self.direct is not None:
            self.direct.set_config(direct_config(config))
        self.config = config

    def favour(self, ranks: Iterable[int]) -> None:
        self._now.favour(ranks)

    def columns(self) -> dict[str, float]:
        return self._now.columns()

    def files(self) -> dict[str, bytes]:
        return self._now.files()

    def state_arrays(self) -> dict[str, np.ndarray]:
        return {**self._now.state_arrays(), "hybrid_switched_at": np.array(self.switched_at)}

    def load_state(self, arrays: dict[str, np.ndarray]) -> None:
        """A checkpoint from the switch on holds the direct GA's population (one written
        before ``hybrid_switched_at`` was: from ``switch_after`` on)."""
        at = int(arrays["hybrid_switched_at"]) if "hybrid_switched_at" in arrays else \
            self.config.genome.switch_after
        if at < 0 or self.wave.generation < at:
            self.wave.load_state(arrays)
            return
        self._switch(at, resuming=True)
        assert self.direct is not None
        self.direct.load_state(arrays)
        if isinstance(self.direct, GeneticAlgorithm):
            # only a checkpoint at the switch has its fresh population still to draw
            self.direct.redraw &= self.direct.generation == at
