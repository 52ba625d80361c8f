"""The genetic algorithm (paper 2.3.2, Table 2) behind an ask/tell interface.

    ga = GeneticAlgorithm(config)
    while ga.generation < config.ga.generations:
        genomes = ga.ask()               # the genomes that need a fitness
        ga.tell([evaluate(g) for g in genomes])

Each generation the evaluated population is sorted by fitness; the ``elites`` best pass
unchanged (and keep their cached fitness while the evaluation settings do not change); every
other member is crossed with a randomly chosen elite, then each of its genes mutates with
probability ``mutation_rate`` (a weight is redrawn from {-1, 0, 1}; a state moves, clipped to
[-1, 1]). The operators (``ga.crossover``, ``ga.mutation``):

- ``npoint`` (the paper): with probability ``crossover_rate``, N-point crossover over the
  flattened genome; ``uniform``: the same, each gene a fair coin;
- ``original`` (the original program): every non-elite copies each gene from its elite with
  probability 1 - 1/int(1 / (1 - crossover_rate)) (2/3 for 0.7, its ``rand() % 3 != 0``);
- mutation ``paper``: a state moves by a uniform step in +-``mutation_range``; ``original``:
  x + s * mutation_range * x with a random sign s (0 counts as 0.01).

All randomness comes from one seeded numpy Generator, drawn in a fixed order, so a seed
fixes the run. Members chosen by hand (``favour``) pass to the next generation as elites,
in place of the weakest elites, whatever their fitness. Each member carries its
``Lineage``: the member of the previous generation it started from, its elite partner and
how much of it came from where. A ``random`` fitness window and ``world.terrain_draw:
random`` are drawn once per generation, after breeding (and ``fitness.jitter_draw: random``,
the robust fitness' copies); the elites are then scored again, and with
``ga.elite_fitness: worst`` each keeps the worst of its scores, and the best can fall.
With ``fitness.jitters_from`` the generations before it are scored plain (no copies); at
it every member is scored again with the copies, and the best starts afresh.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, fields
from typing import Any

import numpy as np

from ..errors import ConfigError
from ..model.config import GAConfig, LabConfig
from ..model.genome import Genome
from ..model.simulation import Evaluation

TERRAIN_SEEDS = 2**31  # a drawn terrain seed is below this (what the lab's seed box shows)
PLAIN = {"fitness.jitters": 0, "fitness.jitters_from": 0}  # before fitness.jitters_from
JITTER_SEEDS = 2**62  # a drawn seed of the robust fitness' copies is in [1, this)


@dataclass
class Lineage:
    """Where each member of a population came from, aligned with its rows. Ranks refer to
    the previous generation's population sorted by fitness (0 = its best)."""

    parent: np.ndarray        # int32: the member it started from, or -1 (fresh random genes)
    partner: np.ndarray       # int32: the elite it was crossed with, or -1
    from_partner: np.ndarray  # float32: fraction of its genes taken from the partner
    mutations: np.ndarray     # int32: genes mutated
    carried: np.ndarray       # bool: passed unchanged as an elite
    favourite: np.ndarray     # bool: carried because it was chosen by hand

    @classmethod
    def fresh(cls, size: int) -> Lineage:
        return cls(np.full(size, -1, np.int32), np.full(size, -1, np.int32),
                   np.zeros(size, np.float32), np.zeros(size, np.int32),
                   np.zeros(size, bool), np.zeros(size, bool))

    def take(self, order: np.ndarray) -> Lineage:
        return Lineage(*(getattr(self, f.name)[order] for f in fields(Lineage)))

    def arrays(self) -> dict[str, np.ndarray]:
        return {f.name: getattr(self, f.name) for f in fields(Lineage)}


def diversity(weights: np.ndarray, states: np.ndarray) -> tuple[float, float]:
    """Genotype diversity of a population: the mean pairwise Hamming distance of the weights
    (as a fraction of the off-diagonal weights), and the mean standard deviation of each
    initial-state gene across the population."""
    size, num = weights.shape[0], weights.shape[1]
    if size < 2:
        return 0.0, 0.0
    flat = weights.reshape(size, -1)[:, ~np.eye(num, dtype=bool).ravel()]
    # per gene: pairs that differ = (n^2 - sum over values of count^2) / 2
    counts = np.stack([(flat == v).sum(axis=0) for v in (-1, 0, 1)])
    differing = (size * size - (counts.astype(np.int64) ** 2).sum(axis=0)) / 2
    hamming = float(differing.mean() / (size * (size - 1) / 2))
    return hamming, float(states.reshape(size, -1).std(axis=0).mean())


@dataclass
class Best:
    """The best individual seen so far."""

    genome: Genome
    fitness: float
    extra: Any
    generation: int
    draw: dict[str, Any] | None = None  # ga.elite_fitness worst: the overrides it was scored
    # under (a generation's draw, perhaps an earlier one's); None: the generation's config


def check_favourites(ranks: list[int], size: int, elites: int) -> None:
    """The one rule for favourites (sorted ranks, 0 = the best): members of the current
    population, at most ``elites`` of them. The message numbers members as the lab shows
    them, #1 (the best) to #size."""
    outside = [r for r in ranks if not 0 <= r < size]
    if outside:
        raise ConfigError(f"favourites must be members #1 to #{size} (ranks 0 to {size - 1}); "
                          f"got #{outside[0] + 1} (rank {outside[0]})")
    if len(ranks) > elites:
        raise ConfigError(f"at most ga.elites = {elites} favourites; got {len(ranks)}")


def original_copy_probability(rate: float) -> float:
    """The original's per-gene coin: ``rand() % int(1 / (1 - rate)) != 0``."""
    if rate >= 1.0:
        return 1.0
    sides = int(1.0 / (1.0 - rate))
    return 1.0 - 1.0 / sides


def random_states(rng: np.random.Generator, ga: GAConfig, shape: tuple[int, ...]
                  ) -> np.ndarray:
    """Initial states uniform in [-1, 1], or on the ``state_grid`` in (-1, 1)."""
    if ga.state_grid == 0:
        return rng.uniform(-1.0, 1.0, size=shape)
    steps = max(1, round(1.0 / ga.state_grid))
    return rng.integers(1 - steps, steps, size=shape) / steps


def random_weights(rng: np.random.Generator, config: LabConfig, size: int,
                   dtype: type = np.int8) -> np.ndarray:
    """Weights uniform over {-1, 0, 1}, (size, num, num); with ``cpg.feedback_gains:
    evolved_from_zero`` the self-weights (the feedback gains' signs) start at 0 (drawn
    and then cleared, so the random stream is the one without feedback)."""
    num = config.num
    weights = rng.integers(-1, 2, size=(size, num, num), dtype=dtype)
    if config.cpg.feedback_gains == "evolved_from_zero":
        weights[:, np.arange(num), np.arange(num)] = 0
    return weights


def mutate_genes(genes: np.ndarray, nw: int, ga: GAConfig, rng: np.random.Generator
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The GA's mutation of flat genomes (rows of ``nw`` weights, then the states): each
    gene mutates with probability ``mutation_rate``, a weight redrawn from {-1, 0, 1}, a
    state moved by the ``ga.mutation`` rule and clipped to [-1, 1]. Returns the weights
    (float), the states and which genes mutated."""
    rows, states = genes.shape[0], genes[:, nw:]
    mutate = rng.random(genes.shape) < ga.mutation_rate
    redraw = rng.integers(-1, 2, size=(rows, nw))
    if ga.mutation == "original":
        sign = np.where(rng.random(states.shape) < 0.5, -1.0, 1.0)
        start = np.where(states == 0.0, 0.01, states)
        moved = start + sign * ga.mutation_range * start
    else:
        moved = states + rng.uniform(-ga.mutation_range, ga.mutation_range, size=states.shape)
    w = np.where(mutate[:, :nw], redraw, genes[:, :nw])
    s = np.where(mutate[:, nw:], np.clip(moved, -1.0, 1.0), states)
    return w, s, mutate


def crossover_mask(rows: int, genes: int, ga: GAConfig, rng: np.random.Generator
                   ) -> np.ndarray:
    """The ``uniform`` or ``npoint`` crossover's mask, (rows, genes): True where a child
    takes its partner's gene (every row crossed)."""
    if ga.crossover == "uniform":
        return rng.random((rows, genes)) < 0.5
    points = min(ga.points, genes - 1)
    # Cut points: distinct positions in 1..genes-1; the child switches parent at each.
    cuts = np.sort(rng.random((rows, genes - 1)).argsort(axis=1)[:, :points] + 1, axis=1)
    position = np.arange(genes)
    switches = (position[None, None, :] >= cuts[:, :, None]).sum(axis=1)
    return np.asarray(switches % 2 == 1)


def partner_mask(rows: int, genes: int, ga: GAConfig, rng: np.random.Generator
                 ) -> np.ndarray:
    """The GA's crossover (``ga.crossover``, ``crossover_rate``, ``points``) as a mask over
    flat genomes, (rows, genes): True where a child takes its partner's gene rather than
    its own parent's. ``original``: each gene with the original's coin; ``npoint`` and
    ``uniform``: a row is crossed with probability ``crossover_rate``, else all False."""
    if ga.crossover == "original":
        return np.asarray(rng.random((rows, genes)) < original_copy_probability(
            ga.crossover_rate))
    crossed = rng.random(rows) < ga.crossover_rate
    return np.asarray(crossover_mask(rows, genes, ga, rng) & crossed[:, None])


def population_arrays(weights: np.ndarray, states: np.ndarray, fitness: np.ndarray,
                      extras: list[Any]) -> dict[str, np.ndarray]:
    """A population and each member's evaluation as plain arrays (for a checkpoint)."""
    records = [e if e is not None else Evaluation(-np.inf, np.nan, np.nan, False)
               for e in extras]
    return dict(weights=weights, states=states, fitness=fitness,
                distance=np.array([e.distance for e in records]),
                energy=np.array([e.energy for e in records]),
                valid=np.array([e.valid for e in records]))


def population_extras(arrays: dict[str, np.ndarray]) -> list[Any]:
    """The members' evaluations back from ``population_arrays``."""
    return [Evaluation(f, d, e, bool(v)) for f, d, e, v in zip(
        arrays["fitness"].tolist(), arrays["distance"].tolist(), arrays["energy"].tolist(),
        arrays["valid"].tolist())]


class GeneticAlgorithm:
    """Elitist GA over CPG genomes; see the module docstring."""

    def __init__(self, config: LabConfig, start: Genome | None = None) -> None:
        self.config = config
        self.start = start  # the first generation's member 0, if given (the rest drawn)
        self.rng = np.random.default_rng(config.ga.seed)
        self.generation = 0
        num = config.num
        self.weights = np.zeros((0, num, num), dtype=np.int8)
        self.states = np.zeros((0, num, 4))
        self.fitness = np.zeros(0)       # of the evaluated population, sorted, best first
        self.extras: list[Any] = []
        self.cached = np.zeros(0, dtype=bool)  # which members' fitness is still valid
        self.best: Best | None = None
        self._asked: np.ndarray | None = None
        self.evaluation_config = config  # what the asked generation is evaluated under
        self.lineage = Lineage.fresh(0)
        self.favourites: list[int] = []  # ranks to carry as elites at the next breeding
        self.redraw = False  # the next ask draws afresh but for rank 0 and the favourites
        # ga.elite_fitness worst: the members' scores before this generation's draw, and
        # the draw each member's score was taken under
        self._scores: tuple[np.ndarray, list[Any], np.ndarray, list[Any]] | None = None
        self._drawn: dict[str, Any] = {}  # this generation's draw
        self.draws: list[dict[str, Any] | None] = []

    # --- settings ------------------------------------------------------------------------
    def set_config(self, config: LabConfig) -> None:
        """Use new settings from the next ``ask``. A new segment count or seed needs a new GA;
        new evaluation settings drop every cached fitness."""
        if config.body.segments != self.config.body.segments:
            raise ConfigError("body.segments changes the genome: start a new run (Reset)")
        if config.ga.seed != self.config.ga.seed:
            raise ConfigError("ga.seed takes effect on a new run (Reset)")
        if config.evaluation_key() != self.config.evaluation_key():
            self.cached[:] = False
            self.best = None  # its fitness was measured differently: not comparable
        self.config = config

    def favour(self, ranks: Iterable[int]) -> None:
        """Carry these members (ranks in the current population, 0 = best) to the next
        generation as elites and breed from them, whatever their fitness."""
        chosen = sorted({int(r) for r in ranks})
        if self._asked is not None:
            raise RuntimeError("favour() between ask() and tell()")
        check_favourites(chosen, len(self.fitness), self.config.ga.elites)
        self.favourites = chosen

    # --- what a run records ------------------------------------------------------------
    @property
    def elite_count(self) -> int:
        return min(self.config.ga.elites, len(self.fitness))

    def columns(self) -> dict[str, float]:
        return {}

    def files(self) -> dict[str, bytes]:
        return {}

    def state_arrays(self) -> dict[str, np.ndarray]:
        """The population (sorted) and each member's record, for the checkpoint (with
        ``ga.elite_fitness: worst``, the draw each score was taken under)."""
        drawn = {"draws": np.array([json.dumps(d) for d in self._aligned_draws()])
                 } if self.draws else {}
        return dict(**population_arrays(self.weights, self.states, self.fitness, self.extras),
                    cached=self.cached, **drawn,
                    **{f"lineage_{k}": v for k, v in self.lineage.arrays().items()})

    def load_state(self, arrays: dict[str, np.ndarray]) -> None:
        self.weights, self.states = arrays["weights"], arrays["states"]
        self.fitness, self.cached = arrays["fitness"], arrays["cached"]
        self.extras = population_extras(arrays)
        self.draws = [json.loads(str(d)) for d in arrays["draws"]] if "draws" in arrays else []
        self.lineage = Lineage(**{f.name: arrays[f"lineage_{f.name}"]
                                  for f in fields(Lineage)})

    # --- ask / tell ----------------------------------------------------------------------
    def ask(self) -> list[Genome]:
        """Breed the next population (the first one at random) and return the genomes whose
        fitness is not known. Asking twice without telling returns the same genomes."""
        if self._asked is None:
            if self.generation == 0:
                self._random_population()
            elif self.redraw:
                self._redraw_around_best()
            else:
                self._breed()
            self.evaluation_config = self._draw_generation()
            if self.config.ga.elite_fitness == "worst":
                self._scores = (self.fitness.copy(), list(self.extras), self.cached.copy(),
                                self._aligned_draws())
            # a window, ground or copies drawn for this generation, or the copies starting
            # now: the kept scores were taken under another evaluation (the plain phase
            # before fitness.jitters_from is the same every generation, so they hold)
            if set(self._drawn) - set(PLAIN) or self._copies_start():
                self.cached[:] = False
            self._asked = np.flatnonzero(~self.cached)
        return [Genome(self.weights[i], self.states[i]) for i in self._asked]

    def tell(self, fitness: Sequence[float], extras: Sequence[Any] | None = None) -> None:
        """Give the fitness (and optionally any per-genome record) of the genomes from ``ask``."""
        if self._asked is None:
            raise RuntimeError("tell() without ask()")
        values = np.asarray(fitness, dtype=np.float64)
        if values.shape != self._asked.shape:
            raise ValueError(f"expected {len(self._asked)} fitness values, got {values.size}")
        extras = list(extras) if extras is not None else [None] * len(values)
        values = np.where(np.isnan(values), -np.inf, values)
        draws: list[dict[str, Any] | None] = [self._drawn] * len(values)
        if self._scores is not None:
            values = self._worst_of_all(values, extras, draws)
        self.fitness[self._asked] = values
        for i, extra in zip(self._asked.tolist(), extras):
            self.extras[i] = extra
        if self._scores is not None:
            for i, draw in zip(self._asked.tolist(), draws):
                self.draws[i] = draw
        self.cached[:] = True
        self._asked = None
        order = np.argsort(-self.fitness, kind="stable")
        self.weights, self.states = self.weights[order], self.states[order]
        self.fitness = self.fitness[order]
        self.extras = [self.extras[i] for i in order.tolist()]
        if self.draws:
            draws = self._aligned_draws()
            self.draws = [draws[i] for i in order.tolist()]
        self.lineage = self.lineage.take(order)
        self.generation += 1
        if self._scores is not None:
            self._scores = None
            self._rescore_best()
        if self._copies_start(self.generation - 1):
            self.best = None  # scored plain until now: not comparable with the copies' scores
        if self.best is None or self.fitness[0] > self.best.fitness:
            self.best = Best(Genome(self.weights[0].copy(), self.states[0].copy()),
                             float(self.fitness[0]), self.extras[0], self.generation,
                             self._rank0_draw())

    def _late_copies(self) -> bool:
        """``fitness.jitters_from``: the robust fitness' copies start at a later generation."""
        return self.config.fitness.jitters_from > 1 and self.config.fitness.jitters > 0

    def _copies_start(self, generation: int | None = None) -> bool:
        """Whether the generation (0-based; default: the one being asked) is the first scored
        with the copies after plain ones."""
        g = self.generation if generation is None else generation
        return self._late_copies() and g > 0 and g + 1 == self.config.fitness.jitters_from

    def _rank0_draw(self) -> dict[str, Any] | None:
        """The draw rank 0's score was taken under: its own (``ga.elite_fitness: worst``);
        the generation's with late copies (every member of a generation is scored under the
        same one there, and the best's file must say whether the copies counted); else none."""
        if self.draws:
            return self.draws[0]
        return dict(self._drawn) if self._late_copies() else None

    def _aligned_draws(self) -> list[dict[str, Any] | None]:
        """The members' draws, one per member (None where not scored yet)."""
        self.draws = (self.draws + [None] * len(self.fitness))[:len(self.fitness)]
        return list(self.draws)

    def _worst_of_all(self, values: np.ndarray, extras: list[Any],
                      draws: list[dict[str, Any] | None]) -> np.ndarray:
        """``ga.elite_fitness: worst``: a member scored before (an elite scored again under
        this generation's draw) keeps the worse of its old score and its new one, with
        that score's record and draw (``extras`` and ``draws`` are updated in place)."""
        assert self._scores is not None and self._asked is not None
        before, records, known, drawn = self._scores
        old = before[self._asked]
        keep = known[self._asked] & (old < values)
        for j in np.flatnonzero(keep).tolist():
            i = int(self._asked[j])
            extras[j], draws[j] = records[i], drawn[i]
        return np.where(keep, old, values)

    def _rescore_best(self) -> None:
        """With ``ga.elite_fitness: worst`` the best may be scored again, and lower: it then
        takes its new score (and ``tell`` compares it with the new rank 0)."""
        best = self.best
        if best is None:
            return
        for i in np.flatnonzero(self.lineage.carried).tolist():
            if (self.fitness[i] < best.fitness
                    and np.array_equal(self.weights[i], best.genome.weights)
                    and np.array_equal(self.states[i], best.genome.initial_state)):
                self.best = Best(best.genome, float(self.fitness[i]), self.extras[i],
                                 self.generation, self.draws[i])
                return

    def _draw_generation(self) -> LabConfig:
        """The generation's evaluation config: the run's, or with what it draws here from
        the GA's generator (the same for every member): with a ``random`` window, a fixed
        window of a whole number of ticks and the fitness scaled to ``fitness.seconds``;
        with ``world.terrain_draw: random``, the terrain seed; with ``fitness.jitter_draw:
        random``, the seed of the robust fitness' copies; before ``fitness.jitters_from``,
        no copies (not a draw: it keeps the elites' scores)."""
        fit, dt = self.config.fitness, self.config.world.step
        drawn: dict[str, object] = {}
        if fit.window == "random":
            ticks = round(self.rng.uniform(fit.min_seconds, fit.seconds) / dt)
            seconds = max(1, ticks) * dt
            drawn |= {"fitness.window": "fixed", "fitness.seconds": seconds,
                      "fitness.scale": fit.seconds / seconds}
        if self.config.world.terrain_draw == "random":
            drawn |= {"world.terrain_draw": "fixed",
                      "world.terrain_seed": int(self.rng.integers(0, TERRAIN_SEEDS))}
        if fit.jitters and self.generation + 1 < fit.jitters_from:
            drawn |= PLAIN  # scored plain until fitness.jitters_from
        elif fit.jitters and fit.jitter_draw == "random":
            drawn |= {"fitness.jitter_draw": "fixed",
                      "fitness.jitter_seed": int(self.rng.integers(1, JITTER_SEEDS))}
        self._drawn = drawn
        return self.config.with_overrides(drawn) if drawn else self.config

    # --- breeding ------------------------------------------------------------------------
    def _random_states(self, shape: tuple[int, ...]) -> np.ndarray:
        return random_states(self.rng, self.config.ga, shape)

    def _random_weights(self, size: int, dtype: type = np.int8) -> np.ndarray:
        return random_weights(self.rng, self.config, size, dtype)

    def _random_population(self) -> None:
        size, num = self.config.ga.population, self.config.num
        self.weights = self._random_weights(size)
        self.states = self._random_states((size, num, 4))
        if self.start is not None:  # drawn all the same: the rest is the plain run's
            self.weights[0], self.states[0] = self.start.weights, self.start.initial_state
        self.fitness = np.full(size, -np.inf)
        self.extras = [None] * size
        self.draws = []
        self.cached = np.zeros(size, dtype=bool)
        self.lineage = Lineage.fresh(size)

    def _redraw_around_best(self) -> None:
        """A fresh random population whose first members are the current best (rank 0) and
        any favourites, their fitness known: only the drawn members are evaluated."""
        keep = [0, *(r for r in self.favourites if 0 < r < len(self.fitness))]
        weights, states = self.weights[keep].copy(), self.states[keep].copy()
        fitness, extras = self.fitness[keep].copy(), [self.extras[r] for r in keep]
        aligned = self._aligned_draws() if self.draws else []
        draws = [aligned[r] for r in keep] if aligned else []
        self._random_population()
        n = len(keep)
        self.weights[:n], self.states[:n], self.fitness[:n] = weights, states, fitness
        self.extras[:n], self.cached[:n] = extras, True
        self.draws = draws
        self.lineage.parent[:n], self.lineage.carried[:n] = keep, True
        self.lineage.favourite[1:n] = True
        self.favourites, self.redraw = [], False

    def _carry_favourites(self) -> np.ndarray:
        """Reorder the population so the elites to carry come first: the favourites, then
        the best of the rest. Returns each row's rank before the reordering."""
        old, elites = len(self.fitness), self.config.ga.elites
        ranks = np.arange(old)
        favourites = [r for r in self.favourites if r < old]
        if favourites:
            others = [r for r in range(old) if r not in set(favourites)]
            top = others[:max(0, elites - len(favourites))]
            ranks = np.array(favourites + top + others[len(top):])
            self.weights, self.states = self.weights[ranks], self.states[ranks]
            self.fitness, self.cached = self.fitness[ranks], self.cached[ranks]
            self.extras = [self.extras[i] for i in ranks.tolist()]
            if self.draws:
                draws = self._aligned_draws()
                self.draws = [draws[i] for i in ranks.tolist()]
        self.favourites = []
        return ranks

    def _breed(self) -> None:
        ga, rng, num = self.config.ga, self.rng, self.config.num
        was_favourite = set(self.favourites)
        ranks = self._carry_favourites()
        size, elites, old = ga.population, ga.elites, len(self.fitness)
        children = size - elites
        nw = num * num
        # Each child starts from the member at its rank (fresh random genes if the
        # population grew), as a flat vector: weights then states.
        base = np.empty((children, nw + 4 * num))
        keep = min(children, max(0, old - elites))
        base[:keep, :nw] = self.weights[elites:elites + keep].reshape(keep, nw)
        base[:keep, nw:] = self.states[elites:elites + keep].reshape(keep, 4 * num)
        fresh = children - keep
        # int64 draws, as ever: numpy's bounded integers use the stream per dtype
        base[keep:, :nw] = self._random_weights(fresh, np.int64).reshape(fresh, nw)
        base[keep:, nw:] = self._random_states((fresh, 4 * num))

        partners = rng.integers(0, min(elites, old), size=children)
        elite_genes = np.concatenate([self.weights[partners].reshape(children, nw),
                                      self.states[partners].reshape(children, 4 * num)], 1)
        from_elite = partner_mask(children, base.shape[1], ga, rng)
        genes = np.where(from_elite, elite_genes, base)

        w, s, mutate = mutate_genes(genes, nw, ga, rng)

        self.weights = np.concatenate([self.weights[:elites],
                                       w.reshape(children, num, num).astype(np.int8)])
        self.states = np.concatenate([self.states[:elites], s.reshape(children, num, 4)])
        self.fitness = np.concatenate([self.fitness[:elites], np.full(children, -np.inf)])
        self.extras = self.extras[:elites] + [None] * children
        self.draws = self.draws[:elites]  # the children's come with their scores
        self.cached = np.concatenate([self.cached[:elites], np.zeros(children, dtype=bool)])
        carried = min(elites, old)
        parent = np.full(size, -1, np.int32)
        parent[:carried] = ranks[:carried]
        parent[elites:elites + keep] = ranks[elites:elites + keep]
        lineage = Lineage.fresh(size)
        lineage.parent[:] = parent
        lineage.carried[:carried] = True
        lineage.favourite[:carried] = [int(r) in was_favourite for r in ranks[:carried]]
        lineage.partner[elites:] = ranks[partners]
        lineage.from_partner[elites:] = from_elite.mean(axis=1)
        lineage.mutations[elites:] = mutate.sum(axis=1)
        self.lineage = lineage

    def _crossover_mask(self, rows: int, genes: int) -> np.ndarray:
        """True where a child takes the elite's gene (``crossover_mask``)."""
        return crossover_mask(rows, genes, self.config.ga, self.rng)
