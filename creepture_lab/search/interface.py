"""The searches a run can use, behind one interface: the paper's GA (``ga.py``),
MAP-Elites (``mapelites.py``, with the ``[qd]`` extra) or random sampling (``random.py``,
the baseline), as ``search.algorithm`` says."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any, Protocol

import numpy as np

from ..errors import ConfigError
from ..model.config import LabConfig
from ..model.genome import Genome
from .ga import Best, GeneticAlgorithm, Lineage
from .random import RandomSearch


class Search(Protocol):
    """What a run (``Evolution``) asks of a search: ask for genomes, tell their fitness,
    and show its current population (best first) and the state to checkpoint."""

    config: LabConfig
    rng: np.random.Generator
    generation: int
    best: Best | None
    evaluation_config: LabConfig  # what the asked genomes are evaluated under
    weights: np.ndarray
    states: np.ndarray
    fitness: np.ndarray
    extras: list[Any]
    lineage: Lineage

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


def make_search(config: LabConfig) -> Search:
    """The search ``config.search.algorithm`` names."""
    if config.search.algorithm == "ga":
        return GeneticAlgorithm(config)
    if config.search.algorithm == "random":
        return RandomSearch(config)
    try:
        from .mapelites import MapElites
    except ImportError as exc:
        raise ConfigError(f"search.algorithm map-elites needs pyribs ({exc.name} is "
                          "missing): pip install 'creepture-lab[qd]'") from None
    return MapElites(config)
