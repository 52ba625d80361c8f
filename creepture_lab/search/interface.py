"""The searches a run can use, behind one interface: the paper's GA (``ga.py``),
MAP-Elites (``mapelites.py``, with the ``[qd]`` extra), random sampling (``random.py``,
the baseline) or CMA-ES (``cma_es.py``), as ``search.algorithm``
says; over a ``wave`` genome's genes (``encoded.py``) when ``genome.encoding`` says so, and
then over direct genes when ``genome.switch_after`` says so (``hybrid.py``)."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any, Protocol

import numpy as np

from ..errors import ConfigError
from ..model.config import LabConfig
from ..model.genome import Genome
from .cma_es import CMAES
from .encoded import EncodedSearch
from .ga import Best, GeneticAlgorithm, Lineage
from .hybrid import HybridSearch
from .random import RandomSearch


class Search(Protocol):
    """What a run (``Evolution``) asks of a search: ask for genomes, tell their fitness,
    and show its current population (best first) and the state to checkpoint."""

    config: LabConfig
    generation: int   # set on resume, as is best
    best: Best | None

    @property
    def rng(self) -> np.random.Generator:
        """Its generator (a checkpoint holds its state)."""

    @property
    def evaluation_config(self) -> LabConfig:
        """What the asked genomes are evaluated under."""

    @property
    def weights(self) -> np.ndarray:
        """The population's weights, (size, num, num), best first; ``states`` likewise."""

    @property
    def states(self) -> np.ndarray: ...
    @property
    def fitness(self) -> np.ndarray: ...
    @property
    def extras(self) -> list[Any]: ...
    @property
    def lineage(self) -> Lineage: ...

    @property
    def elite_count(self) -> int:
        """How many of the population are elites (passed on unchanged)."""

    def ask(self) -> list[Genome]: ...
    def tell(self, fitness: Sequence[float], extras: Sequence[Any] | None = None) -> None: ...
    def set_config(self, config: LabConfig) -> None: ...
    def favour(self, ranks: Iterable[int]) -> None: ...

    def columns(self) -> dict[str, float]:
        """history.csv columns of this search beyond the GA's."""

    def files(self) -> dict[str, bytes]:
        """Files of the run directory it rewrites each generation, by name."""

    def state_arrays(self) -> dict[str, np.ndarray]:
        """Its population or archive, for the checkpoint."""

    def load_state(self, arrays: dict[str, np.ndarray]) -> None:
        """Take back what ``state_arrays`` gave (from a checkpoint)."""


def make_search(config: LabConfig, start: Genome | None = None) -> Search:
    """The search ``config.search.algorithm`` names, over the genes ``genome.encoding``
    names; ``start``, a genome of the body (``grow``), is its starting point: a member of
    the GA's first generation, CMA-ES' first mean."""
    if config.genome.switch_after:
        return HybridSearch(config, _make, start)
    if config.genome.encoding != "direct":
        return EncodedSearch(config, _make, start)
    return _make(config, start)


def _make(config: LabConfig, start: Genome | None = None) -> Search:
    if config.search.algorithm == "cma-es":
        return CMAES(config, start)
    if config.search.algorithm == "ga":
        return GeneticAlgorithm(config, start)
    if config.search.algorithm == "random":
        return RandomSearch(config, start)
    if start is not None:
        raise ConfigError("a map-elites run starts from random genomes (no --from)")
    try:
        from .mapelites import MapElites
    except ImportError as exc:
        raise ConfigError(f"search.algorithm map-elites needs pyribs ({exc.name} is "
                          "missing): pip install 'creepture-lab[qd]'") from None
    return MapElites(config)
