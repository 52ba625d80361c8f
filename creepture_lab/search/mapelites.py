"""MAP-Elites (Mouret and Clune 2015) over this genome, behind the GA's ask/tell interface.

A grid over two behaviour descriptors (``search.descriptor_x``, ``descriptor_y``, each in
[0, 1]; ``descriptors.py``) keeps in each cell the fittest genome whose gait fell there.
The first generation evaluates ``search.initial`` random genomes; every later one
``search.batch`` children of elites. Each parent is the fittest of ``search.tournament``
elites drawn uniformly from the archive (1: an elite chosen uniformly). With
``search.emitter: crossover`` a child is two such parents crossed by the GA's own operator
(``ga.partner_mask``: ``ga.crossover``, ``crossover_rate``, ``points``; the first parent's
genes where the mask is False, the second's where True), with ``mutation`` a copy of one;
then it is mutated by the GA's own operator (``ga.mutate_genes``: weights redrawn from
{-1, 0, 1}, states moved and clipped, each gene with probability ``ga.mutation_rate``).

pyribs (the ``[qd]`` extra) holds the archive: a ``GridArchive``, whose insertion rule is
MAP-Elites' (a cell takes a genome that beats its elite; of several in one batch, the
fittest, the first on a tie). The emitter is ours (``GenomeEmitter``, a pyribs emitter). We
drive ask and tell ourselves rather than through a pyribs ``Scheduler``, because:

- an evaluation whose physics broke has fitness -inf and no descriptors, which
  ``GridArchive.add`` refuses; the Scheduler hands it every solution it asked for, so the
  broken ones must be left out before the archive sees them;
- resuming bit for bit needs one random stream (ours, checkpointed) and an archive rebuilt
  from the checkpoint: parents are drawn from the elites in cell-index order, which does not
  depend on the order pyribs stored them in, and the QD score is summed in that order too
  (pyribs' running sum would differ in its last bits after a rebuild).

The "population" this search shows a run (``weights``, ``fitness``, ...) is the archive's
elites, best first, so a run's history rows and generations.bin describe the map.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np
from ribs.archives import ArchiveBase, GridArchive
from ribs.emitters import EmitterBase

from ..errors import ConfigError
from ..model.config import LabConfig
from ..model.descriptors import NAMES
from ..model.genome import Genome
from ..model.simulation import Evaluation
from .cma_mae import ThresholdEmitters
from .ga import Best, Lineage, mutate_genes, partner_mask, random_states, random_weights
from .repertoire import ARCHIVE_FILE, Elites, archive_bytes, qd_score

_STATE_PREFIX = "archive_"  # checkpoint keys of the archive's arrays


def in_cell_order(archive: ArchiveBase, field: str) -> np.ndarray:
    """One field of the archive's elites, in cell-index order (not pyribs' storage order,
    which a rebuilt archive does not keep)."""
    return np.asarray(archive.data(field)[np.argsort(archive.data("index"))])


class GenomeEmitter(EmitterBase):
    """Genomes as flat rows (num x num weights, then num x 4 initial states): random ones
    while the archive is empty, then children of elites (``search.emitter``, chosen by
    ``search.tournament``; the module docstring)."""

    def __init__(self, archive: GridArchive, config: LabConfig,
                 rng: np.random.Generator) -> None:
        num = config.num
        size = num * num + 4 * num
        super().__init__(archive, solution_dim=size, bounds=None,
                         lower_bounds=np.full(size, -1.0), upper_bounds=np.full(size, 1.0))
        self.config = config
        self.rng = rng

    def ask(self) -> np.ndarray:
        if self.archive.empty:
            return self._random(self.config.search.initial)
        parents = in_cell_order(self.archive, "solution")
        fitness = in_cell_order(self.archive, "objective")
        search, batch = self.config.search, self.config.search.batch
        picked = parents[self._choose(fitness, batch)]
        if search.emitter == "crossover":
            partners = parents[self._choose(fitness, batch)]
            picked = np.where(partner_mask(batch, picked.shape[1], self.config.ga, self.rng),
                              partners, picked)
        nw = self.config.num ** 2
        weights, states, _ = mutate_genes(picked, nw, self.config.ga, self.rng)
        return np.concatenate([weights, states], axis=1)

    def _choose(self, fitness: np.ndarray, count: int) -> np.ndarray:
        """``count`` parents (rows of the elites in cell-index order): each the fittest of
        ``search.tournament`` drawn uniformly with replacement (the first drawn on a tie)."""
        k = self.config.search.tournament
        if k == 1:  # the draw of the emitter before tournaments existed
            return self.rng.integers(0, len(fitness), size=count)
        drawn = self.rng.integers(0, len(fitness), size=(count, k))
        return np.asarray(drawn[np.arange(count), np.argmax(fitness[drawn], axis=1)])

    def _random(self, count: int) -> np.ndarray:
        num = self.config.num
        weights = random_weights(self.rng, self.config, count).reshape(count, num * num)
        states = random_states(self.rng, self.config.ga, (count, num * 4))
        return np.concatenate([weights.astype(np.float64), states], axis=1)


class MapElites:
    """MAP-Elites with a pyribs GridArchive and a ``GenomeEmitter``; see the module
    docstring. The same ask/tell as ``GeneticAlgorithm``."""

    def __init__(self, config: LabConfig) -> None:
        self.config = config
        self.rng = np.random.default_rng(config.ga.seed)
        self.generation = 0
        self.best: Best | None = None
        self.evaluation_config = config  # nothing is drawn per generation (LabConfig checks)
        self.archive = self._new_archive(config)
        self.emitter = GenomeEmitter(self.archive, config, self.rng)
        self.mae = self._new_mae(config)
        self._asked: np.ndarray | None = None
        self._show(self._elites())

    def _new_mae(self, config: LabConfig) -> ThresholdEmitters | None:
        """CMA-MAE's instances and thresholds under ``search.emitter: cma-mae``."""
        if config.search.emitter != "cma-mae":
            return None
        return ThresholdEmitters(config, self.rng, config.search.cells_x * config.search.cells_y)

    @staticmethod
    def _new_archive(config: LabConfig) -> GridArchive:
        s = config.search
        return GridArchive(solution_dim=config.num ** 2 + 4 * config.num,
                           dims=[s.cells_x, s.cells_y], ranges=[(0.0, 1.0), (0.0, 1.0)],
                           qd_score_offset=s.qd_offset, seed=config.ga.seed,
                           extra_fields={"descriptors": ((len(NAMES),), np.float64),
                                         "distance": ((), np.float64),
                                         "energy": ((), np.float64),
                                         "found": ((), np.int32)})

    # --- settings --------------------------------------------------------------------------
    def set_config(self, config: LabConfig) -> None:
        """New settings from the next ``ask``: the mutation, the batch, the generations, the
        emitter (CMA-MAE's instances start afresh when their batch, number or step size
        changes; its thresholds stay). What the elites were scored or placed by cannot
        change in a run."""
        old = self.config
        if config.body.segments != old.body.segments or config.ga.seed != old.ga.seed:
            raise ConfigError("body.segments and ga.seed take effect on a new run")
        grid = ("algorithm", "descriptor_x", "descriptor_y", "cells_x", "cells_y", "qd_offset")
        if config.evaluation_key() != old.evaluation_key() or \
                any(getattr(config.search, k) != getattr(old.search, k) for k in grid):
            raise ConfigError("a map-elites run keeps its evaluation settings and its grid "
                              "(its elites were scored by them): start a new run")
        if config.search.emitter != "cma-mae":
            self.mae = None
        elif self.mae is None:
            self.mae = self._new_mae(config)
        elif any(getattr(config.search, k) != getattr(old.search, k)
                 for k in ("batch", "emitters", "sigma")):
            self.mae.instances, self.mae.idle = [], []
        self.config = self.evaluation_config = self.emitter.config = config
        if self.mae is not None:
            self.mae.config = config

    def favour(self, ranks: Iterable[int]) -> None:
        if list(ranks):
            raise ConfigError("favourites steer the GA; a map-elites run has none")

    # --- ask / tell ------------------------------------------------------------------------
    def ask(self) -> list[Genome]:
        """The genomes to evaluate next; asking twice without telling returns the same."""
        if self._asked is None:
            if self.mae is not None and not self.archive.empty:
                self._asked = self.mae.ask(in_cell_order(self.archive, "solution"))
            else:
                self._asked = self.emitter.ask()
        nw, num = self.config.num ** 2, self.config.num
        return [Genome(row[:nw].reshape(num, num).astype(np.int8), row[nw:].reshape(num, 4))
                for row in self._asked]

    def tell(self, fitness: Sequence[float], extras: Sequence[Any] | None = None) -> None:
        """Fitness and evaluations (``Evaluation``, with descriptors) of the asked genomes;
        those whose physics broke (non-finite fitness or descriptors) are left out."""
        if self._asked is None:
            raise RuntimeError("tell() without ask()")
        values = np.asarray(fitness, dtype=np.float64)
        if values.shape != (len(self._asked),) or extras is None or \
                len(extras) != len(values):
            raise ValueError(f"expected {len(self._asked)} fitness values and evaluations")
        described = np.array([[e.descriptors.get(n, np.nan) for n in NAMES] for e in extras],
                             dtype=np.float64).reshape(len(values), len(NAMES))
        ok = np.isfinite(values) & np.isfinite(described).all(axis=1)
        axes = [NAMES.index(self.config.search.descriptor_x),
                NAMES.index(self.config.search.descriptor_y)]
        if ok.any():
            self.archive.add(solution=self._asked[ok], objective=values[ok],
                             measures=described[ok][:, axes], descriptors=described[ok],
                             distance=np.array([e.distance for e in extras])[ok],
                             energy=np.array([e.energy for e in extras])[ok],
                             found=np.full(int(ok.sum()), self.generation + 1, np.int32))
        if self.mae is not None and self.mae.instances:
            cells = np.full(len(values), -1, dtype=np.int64)
            if ok.any():
                cells[ok] = self.archive.index_of(described[ok][:, axes])
            self.mae.tell(cells, values, in_cell_order(self.archive, "solution"))
        self._asked = None
        self.generation += 1
        self._show(self._elites())

    # --- what a run records ----------------------------------------------------------------
    @property
    def elite_count(self) -> int:
        return len(self.fitness)

    def columns(self) -> dict[str, float]:
        """history.csv's map-elites columns: coverage and QD score."""
        elites = self._elites()
        cells = self.config.search.cells_x * self.config.search.cells_y
        return {"coverage": len(elites) / cells,
                "qd_score": qd_score(elites.fitness, self.config.search.qd_offset)}

    def files(self) -> dict[str, bytes]:
        """Files of the run directory to rewrite each generation: the archive."""
        return {ARCHIVE_FILE: archive_bytes(self._elites(), self.config, self.generation)}

    def state_arrays(self) -> dict[str, np.ndarray]:
        """The archive and CMA-MAE's state, for the checkpoint (the random stream goes in
        its metadata)."""
        arrays = self._elites().arrays(_STATE_PREFIX)
        return arrays | self.mae.state_arrays() if self.mae is not None else arrays

    def load_state(self, arrays: dict[str, np.ndarray]) -> None:
        """Rebuild the archive from ``state_arrays``; the same elites in the same cells."""
        elites = Elites.from_arrays(arrays, _STATE_PREFIX)
        self.archive = self._new_archive(self.config)
        self.emitter = GenomeEmitter(self.archive, self.config, self.rng)
        self.mae = self._new_mae(self.config)
        if self.mae is not None:
            self.mae.load_state(arrays)
        if len(elites):
            num = self.config.num
            solution = np.concatenate([elites.weights.reshape(len(elites), num * num),
                                       elites.states.reshape(len(elites), 4 * num)], axis=1)
            axes = [NAMES.index(self.config.search.descriptor_x),
                    NAMES.index(self.config.search.descriptor_y)]
            self.archive.add(solution=solution.astype(np.float64), objective=elites.fitness,
                             measures=elites.descriptors[:, axes],
                             descriptors=elites.descriptors, distance=elites.distance,
                             energy=elites.energy, found=elites.found)
        self._show(elites)

    # --- helpers ---------------------------------------------------------------------------
    def _elites(self) -> Elites:
        """The archive's elites in cell-index order."""
        num = self.config.num
        data = self.archive.data()
        order = np.argsort(data["index"])
        solution = data["solution"][order]
        return Elites(index=data["index"][order].astype(np.int64),
                      fitness=data["objective"][order],
                      descriptors=data["descriptors"][order].reshape(-1, len(NAMES)),
                      distance=data["distance"][order], energy=data["energy"][order],
                      found=data["found"][order].astype(np.int32),
                      weights=solution[:, :num * num].reshape(-1, num, num).astype(np.int8),
                      states=solution[:, num * num:].reshape(-1, num, 4))

    def _show(self, elites: Elites) -> None:
        """The elites as the run's population, best first (cell-index order on a tie), and
        the best so far (an elite is only ever replaced by a fitter one)."""
        order = np.argsort(-elites.fitness, kind="stable")
        self.weights, self.states = elites.weights[order], elites.states[order]
        self.fitness = elites.fitness[order]
        self.extras: list[Any] = [
            Evaluation(float(elites.fitness[i]), float(elites.distance[i]),
                       float(elites.energy[i]),
                       descriptors=dict(zip(NAMES, elites.descriptors[i].tolist())))
            for i in order.tolist()]
        self.lineage = Lineage.fresh(len(order))
        if len(order) and (self.best is None or self.fitness[0] > self.best.fitness):
            top = int(order[0])
            self.best = Best(Genome(self.weights[0].copy(), self.states[0].copy()),
                             float(self.fitness[0]), self.extras[0], int(elites.found[top]))
