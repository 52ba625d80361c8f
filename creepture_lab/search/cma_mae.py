"""CMA-MAE (Fontaine and Nikolaidis 2023), map-elites' ``search.emitter: cma-mae``.

``search.emitters`` CMA-ES instances share each generation's ``search.batch`` evaluations
(the first ``batch % emitters`` one more). Each is the lab's CMA-ES with margin
(``cma_es.py``: ternary weights in {-1, 0, 1}, states on ``ga.state_grid``), started at an
elite drawn uniformly from the map with step size ``search.sigma``. Every cell e has a
threshold t_e, at first ``search.qd_offset`` (CMA-MAE's min_f). A genome with fitness f in
cell e improves it by f - t_e; each instance ranks its genomes by that improvement (a
broken evaluation last) and updates its distribution by the ranking. Then each cell that
k genomes of the batch beat (f > t_e) moves to

    t_e <- (1 - alpha)^k t_e + (1 - (1 - alpha)^k) * mean of their f,

alpha = ``search.learning_rate`` (the paper's batch rule). alpha = 1 makes t_e the cell's
elite, as CMA-ME ranks (Fontaine et al. 2020); a small alpha lets a cell that keeps
improving keep drawing the search. An instance that improved no cell for
``search.patience`` generations running (1: pyribs' ``no_improvement`` rule), or whose
distribution has converged (``should_stop``), restarts at another elite.

The first ``search.fitness_emitters`` instances rank by fitness instead, as CMA-ME's
optimizing emitters do (Fontaine et al. 2020): they climb towards the map's best elite,
adding the cells they pass, and restart only when their distribution has converged.

The map itself, what the run shows and saves, is the elitist archive of ``mapelites.py``:
a cell keeps its fittest genome. The thresholds live here, as plain numbers, rather than in
a second pyribs archive with a learning rate: a checkpoint holds them and each instance's
distribution as arrays, and a resumed run is the uninterrupted one (pyribs' own
``EvolutionStrategyEmitter`` has no margin for integer genes and its state is pickled).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..errors import RunError
from ..model.config import LabConfig
from .cma_es import WORST, distribution_arrays, load_distribution, margin_cma, on_grid

if TYPE_CHECKING:
    from cmaes import CMAwM

_PREFIX = "mae_"  # checkpoint keys


def shares(batch: int, emitters: int) -> list[int]:
    """Each instance's genomes a generation: ``batch`` split as evenly as it goes."""
    return [batch // emitters + (i < batch % emitters) for i in range(emitters)]


def batch_thresholds(thresholds: np.ndarray, cells: np.ndarray, fitness: np.ndarray,
                     rate: float) -> np.ndarray:
    """The thresholds after a batch: each cell beaten by k of the batch's genomes (cells,
    -1 for none) moves by CMA-MAE's batch rule (the module docstring)."""
    out = thresholds.copy()
    beats = (cells >= 0) & (fitness > thresholds[np.maximum(cells, 0)])
    for cell in np.unique(cells[beats]).tolist():
        values = fitness[beats & (cells == cell)]
        keep = 1.0
        for _ in range(len(values)):  # (1 - alpha)^k by products: exact on every machine
            keep *= 1.0 - rate
        mean = sum(values.tolist()) / len(values)  # in order: the same bits everywhere
        out[cell] = keep * thresholds[cell] + (1.0 - keep) * mean
    return out


class ThresholdEmitters:
    """The CMA-ES instances and the cells' thresholds of a CMA-MAE map (module docstring).
    Genes are flat rows, weights then states, as the map's solutions."""

    def __init__(self, config: LabConfig, rng: np.random.Generator, cells: int) -> None:
        self.config = config
        self.rng = rng
        self.thresholds = np.full(cells, config.search.qd_offset, dtype=np.float64)
        self.instances: list[CMAwM] = []
        self.idle: list[int] = []  # each instance's generations in a row improving nothing
        self.restarts = 0
        self._raw: list[np.ndarray] = []

    @property
    def _nw(self) -> int:
        return self.config.num ** 2

    def _at_elite(self, elites: np.ndarray, size: int) -> CMAwM:
        """A fresh instance of ``size`` genomes a generation at an elite drawn uniformly
        (``elites``: rows in cell-index order)."""
        mean = elites[int(self.rng.integers(0, len(elites)))].astype(np.float64)
        return margin_cma(mean, self._nw, self.config.search.sigma, size,
                          int(self.rng.integers(0, 2**31)))

    def ask(self, elites: np.ndarray) -> np.ndarray:
        """The batch's genes on their grid (``cma_es.on_grid``), instance by instance."""
        sizes = shares(self.config.search.batch, self.config.search.emitters)
        while len(self.instances) < len(sizes):
            self.instances.append(self._at_elite(elites, sizes[len(self.instances)]))
            self.idle.append(0)
        self._raw, rows = [], []
        for cma in self.instances:
            pairs = [cma.ask() for _ in range(cma.population_size)]
            self._raw.append(np.array([p[1] for p in pairs]))
            weights, states = on_grid(np.array([p[0] for p in pairs]), self._nw,
                                      self.config.ga.state_grid)
            rows.append(np.concatenate([weights.astype(np.float64), states], axis=1))
        return np.concatenate(rows)

    def tell(self, cells: np.ndarray, fitness: np.ndarray, elites: np.ndarray) -> None:
        """Rank by improvement, update each instance, then the thresholds; restart the
        instances that improved nothing or converged, at elites of the updated map."""
        safe = np.maximum(cells, 0)
        ok = (cells >= 0) & np.isfinite(fitness)
        improvement = np.where(ok, fitness - self.thresholds[safe], -np.inf)
        score = np.where(ok, fitness, -np.inf)
        optimizing = self.config.search.fitness_emitters
        start = 0
        for i, cma in enumerate(self.instances):
            raw = self._raw[i]
            mine = improvement[start:start + len(raw)]
            ranked = score[start:start + len(raw)] if i < optimizing else mine
            start += len(raw)
            loss = np.where(np.isfinite(ranked), -ranked, WORST)  # CMA-ES minimises
            cma.tell(list(zip(raw, loss.tolist())))
            self.idle[i] = 0 if (mine > 0).any() else self.idle[i] + 1
            # an optimizing instance climbs through cells it does not improve: only its
            # own convergence restarts it (CMA-ME's rule)
            idle = i >= optimizing and self.idle[i] >= self.config.search.patience
            if idle or cma.should_stop():
                self.restarts += 1
                self.instances[i] = self._at_elite(elites, cma.population_size)
                self.idle[i] = 0
        self.thresholds = batch_thresholds(self.thresholds, np.where(ok, cells, -1),
                                           np.where(ok, fitness, -np.inf),
                                           self.config.search.learning_rate)
        self._raw = []

    # --- the checkpoint -------------------------------------------------------------------
    def state_arrays(self) -> dict[str, np.ndarray]:
        arrays = {f"{_PREFIX}thresholds": self.thresholds,
                  f"{_PREFIX}restarts": np.array(self.restarts),
                  f"{_PREFIX}idle": np.array(self.idle, dtype=np.int64)}
        for i, cma in enumerate(self.instances):
            arrays |= distribution_arrays(cma, f"{_PREFIX}{i}_")
        return arrays

    def load_state(self, arrays: dict[str, np.ndarray]) -> None:
        try:
            self.thresholds = np.array(arrays[f"{_PREFIX}thresholds"], dtype=np.float64)
            self.restarts = int(arrays[f"{_PREFIX}restarts"])
            # before search.patience, an idle instance restarted at once: none was idle
            idle = [int(n) for n in arrays.get(f"{_PREFIX}idle", ())]
        except KeyError:
            raise RunError("the checkpoint holds no CMA-MAE state; start a new run") from None
        count = sum(1 for k in arrays if k.startswith(_PREFIX) and k.endswith("_numbers"))
        genes = self._nw + 4 * self.config.num
        self.instances = []
        for i in range(count):
            # a placeholder (its state is replaced); 4 genomes: no warning from cmaes
            cma = margin_cma(np.zeros(genes), self._nw, self.config.search.sigma, 4, 0)
            load_distribution(cma, arrays, f"{_PREFIX}{i}_")
            self.instances.append(cma)
        self.idle = idle or [0] * count
