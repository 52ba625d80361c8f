import numpy as np
import pytest

from creepture_lab.errors import ConfigError
from creepture_lab.model.config import LabConfig
from creepture_lab.search.ga import GeneticAlgorithm

CFG = LabConfig().with_overrides({"body.segments": 2, "ga.population": 20, "ga.elites": 5})


def fake_fitness(genomes):
    """A cheap deterministic objective: the sum of the genes."""
    return [float(g.weights.sum() + g.initial_state.sum()) for g in genomes]


def test_ask_tell_caches_elites_and_keeps_them_unchanged():
    ga = GeneticAlgorithm(CFG)
    first = ga.ask()
    assert len(first) == 20 and ga.ask() == first  # asking again: the same genomes
    ga.tell(fake_fitness(first))
    assert ga.generation == 1 and np.all(np.diff(ga.fitness) <= 0)  # sorted, best first
    elites = [(w.copy(), s.copy()) for w, s in zip(ga.weights[:5], ga.states[:5])]
    second = ga.ask()
    assert len(second) == 15  # elites keep their fitness
    for (w, s), w2, s2 in zip(elites, ga.weights[:5], ga.states[:5]):
        assert np.array_equal(w, w2) and np.array_equal(s, s2)
    ga.tell(fake_fitness(second))
    assert ga.best.fitness == ga.fitness[0]


def test_changed_evaluation_settings_invalidate_the_cache():
    ga = GeneticAlgorithm(CFG)
    ga.tell(fake_fitness(ga.ask()))
    ga.set_config(CFG.with_value("ga.mutation_rate", 0.2))  # GA setting: cache stays
    assert len(ga.ask()) == 15
    ga.tell(fake_fitness(ga.ask()))
    ga.set_config(CFG.with_value("cpg.beta", 4.0))  # evaluation setting: re-evaluate all
    assert len(ga.ask()) == 20
    with pytest.raises(ConfigError, match="Reset"):
        ga.set_config(CFG.with_value("body.segments", 3))


def test_population_can_grow_and_shrink_between_generations():
    ga = GeneticAlgorithm(CFG)
    ga.tell(fake_fitness(ga.ask()))
    ga.set_config(CFG.with_value("ga.population", 30))
    ga.tell(fake_fitness(ga.ask()))
    assert len(ga.fitness) == 30
    ga.set_config(CFG.with_overrides({"ga.population": 8, "ga.elites": 2}))
    assert len(ga.ask()) == 6
    ga.tell(fake_fitness(ga.ask()))
    assert len(ga.fitness) == 8


def test_same_seed_same_run_other_seed_other_run():
    def run(seed):
        ga = GeneticAlgorithm(CFG.with_value("ga.seed", seed))
        for _ in range(5):
            ga.tell(fake_fitness(ga.ask()))
        return ga.weights.copy(), ga.states.copy()

    a, b, c = run(1), run(1), run(2)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
    assert not np.array_equal(a[1], c[1])


def test_it_optimises():
    ga = GeneticAlgorithm(CFG.with_value("ga.mutation_rate", 0.1))
    ga.tell(fake_fitness(ga.ask()))
    start = ga.fitness[0]
    for _ in range(40):
        ga.tell(fake_fitness(ga.ask()))
    assert ga.fitness[0] > start + 5


@pytest.mark.parametrize("kind", ["npoint", "uniform"])
def test_crossover_mixes_an_elite_into_each_child(kind):
    cfg = CFG.with_overrides({"ga.crossover": kind, "ga.crossover_rate": 1.0,
                              "ga.mutation_rate": 0.0, "ga.points": 3})
    ga = GeneticAlgorithm(cfg)
    ga.tell(fake_fitness(ga.ask()))
    parents = np.concatenate([ga.weights.reshape(20, -1), ga.states.reshape(20, -1)], 1)
    ga.ask()
    children = np.concatenate([ga.weights.reshape(20, -1), ga.states.reshape(20, -1)], 1)
    for i in range(5, 20):
        own = children[i] == parents[i]
        from_some_elite = (children[i][None] == parents[:5]).any(0)
        assert (own | from_some_elite).all()  # every gene from itself or an elite
    if kind == "npoint":
        mask = ga._crossover_mask(200, 40)
        assert ((np.diff(mask.astype(int), axis=1) != 0).sum(1) <= 3).all()


def test_mutation_stays_in_range():
    cfg = CFG.with_overrides({"ga.mutation_rate": 1.0, "ga.mutation_range": 2.0,
                              "ga.crossover_rate": 0.0})
    ga = GeneticAlgorithm(cfg)
    for _ in range(5):
        ga.tell(fake_fitness(ga.ask()))
    assert np.abs(ga.states).max() <= 1.0
    assert set(np.unique(ga.weights)) <= {-1, 0, 1}
