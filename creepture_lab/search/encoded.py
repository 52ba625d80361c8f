"""A search over a ``wave`` genome's genes (``genome.encoding: wave``), seen from outside as
a search over whole genomes.

The inner search (any of them) evolves 2-segment genomes under the run's config with
``body.segments: 2``; everything the run reads (the genomes asked, the population, the best)
is expanded to the body's segments (model/encoding.py), and the genomes are evaluated under
the run's own body. Its checkpoint holds the genes."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Iterable, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import ConfigError
from ..model import encoding
from ..model.config import LabConfig
from ..model.genome import Genome
from .ga import Best, Lineage

if TYPE_CHECKING:
    from .interface import Search


def gene_config(config: LabConfig) -> LabConfig:
    """The config the inner search runs under: the run's with the genes' body (no damage:
    it names joints of the whole body)."""
    segments = encoding.gene_segments(config.genome.encoding, config.body.segments)
    body = dataclasses.replace(config.body, segments=segments, damage="")
    return dataclasses.replace(config, body=body)


class EncodedSearch:
    """``Search`` over genes, expanded to whole genomes (see the module docstring)."""

    def __init__(self, config: LabConfig, make: Callable[[LabConfig, Genome | None], Search],
                 start: Genome | None = None) -> None:
        self.config = config
        self.inner = make(gene_config(config), None if start is None else
                          encoding.genes(start, config.genome.wave_states))
        self._best: tuple[Best | None, Best | None] = (None, None)  # (inner's, expanded)
        self._population: tuple[Any, ...] = (None, None, None, None)  # inner's, then expanded

    def _expanded(self) -> tuple[np.ndarray, np.ndarray]:
        """The population as whole genomes, expanded once per population."""
        weights, states = self.inner.weights, self.inner.states
        if weights is not self._population[0] or states is not self._population[1]:
            genome = self.config.genome
            self._population = (weights, states, *encoding.expand(
                genome.encoding, weights, states, self.config.body.segments,
                genome.wave_states))
        return self._population[2], self._population[3]

    def _genome(self, genes: Genome) -> Genome:
        return encoding.expand_genome(self.config.genome.encoding, genes,
                                      self.config.body.segments, self.config.genome.wave_states)

    # --- what the run reads ---------------------------------------------------------------
    @property
    def rng(self) -> np.random.Generator:
        return self.inner.rng

    @property
    def generation(self) -> int:
        return self.inner.generation

    @generation.setter
    def generation(self, value: int) -> None:
        self.inner.generation = value

    @property
    def best(self) -> Best | None:
        inner = self.inner.best
        if inner is not self._best[0]:  # expanded once per new best: the run checks identity
            self._best = (inner, None if inner is None else dataclasses.replace(
                inner, genome=self._genome(inner.genome)))
        return self._best[1]

    @best.setter
    def best(self, best: Best | None) -> None:
        inner = None if best is None else dataclasses.replace(
            best, genome=encoding.genes(best.genome, self.config.genome.wave_states)
            if self.config.genome.encoding == "wave" else best.genome)
        self.inner.best = inner
        self._best = (inner, best)

    @property
    def evaluation_config(self) -> LabConfig:
        drawn = self.inner.evaluation_config  # a generation's window or terrain, if drawn
        return dataclasses.replace(drawn, body=self.config.body)

    @property
    def weights(self) -> np.ndarray:
        return self._expanded()[0]

    @property
    def states(self) -> np.ndarray:
        return self._expanded()[1]

    @property
    def fitness(self) -> np.ndarray:
        return self.inner.fitness

    @property
    def extras(self) -> list[Any]:
        return self.inner.extras

    @property
    def lineage(self) -> Lineage:
        return self.inner.lineage

    @property
    def elite_count(self) -> int:
        return self.inner.elite_count

    # --- ask / tell and the rest, passed on -----------------------------------------------
    def ask(self) -> list[Genome]:
        return [self._genome(g) for g in self.inner.ask()]

    def tell(self, fitness: Sequence[float], extras: Sequence[Any] | None = None) -> None:
        self.inner.tell(fitness, extras)

    def set_config(self, config: LabConfig) -> None:
        if config.genome != self.config.genome:
            raise ConfigError("genome.encoding and genome.wave_states change the genes: start "
                              "a new run (Reset)")
        self.inner.set_config(gene_config(config))
        self.config = config

    def favour(self, ranks: Iterable[int]) -> None:
        self.inner.favour(ranks)

    def columns(self) -> dict[str, float]:
        return self.inner.columns()

    def files(self) -> dict[str, bytes]:
        return self.inner.files()

    def state_arrays(self) -> dict[str, np.ndarray]:
        return self.inner.state_arrays()

    def load_state(self, arrays: dict[str, np.ndarray]) -> None:
        self.inner.load_state(arrays)
