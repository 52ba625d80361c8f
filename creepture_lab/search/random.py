"""Random sampling: the honest baseline a search must beat (Yosinski et al., ECAL 2011: of
six gait searches on a real quadruped, two beat it).

Each generation keeps the ``ga.elites`` fittest genomes found so far, unchanged (so the
lab's population, best.yaml and history read as a GA's do), and draws the rest afresh,
uniformly at random exactly as the GA's first generation is drawn; nothing is bred. So after
N evaluations its best is the best of N random genomes, and it spends evaluations as the GA
does: population - elites new genomes a generation."""

from __future__ import annotations

import numpy as np

from .ga import GeneticAlgorithm, Lineage


class RandomSearch(GeneticAlgorithm):
    """``search.algorithm: random``: the GA's machinery (seed, elites, favourites,
    checkpoint) with breeding replaced by fresh random genomes."""

    def _breed(self) -> None:
        was_favourite = set(self.favourites)
        ranks = self._carry_favourites()
        size, num = self.config.ga.population, self.config.num
        carried = min(self.config.ga.elites, len(self.fitness))
        fresh = size - carried
        self.weights = np.concatenate([self.weights[:carried], self._random_weights(fresh)])
        self.states = np.concatenate([self.states[:carried],
                                      self._random_states((fresh, num, 4))])
        self.fitness = np.concatenate([self.fitness[:carried], np.full(fresh, -np.inf)])
        self.extras = self.extras[:carried] + [None] * fresh
        self.cached = np.concatenate([self.cached[:carried], np.zeros(fresh, dtype=bool)])
        lineage = Lineage.fresh(size)
        lineage.parent[:carried] = ranks[:carried]
        lineage.carried[:carried] = True
        lineage.favourite[:carried] = [int(r) in was_favourite for r in ranks[:carried]]
        self.lineage = lineage
