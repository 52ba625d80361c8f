"""search.algorithm: cma-es (search/cma_es.py), directly and over wave genes, with the GA's
guarantees: a seed gives one run on 1 or 2 workers and either engine, a resume after SIGKILL
equals the uninterrupted run on either engine, a clean stop, one-line errors."""

from __future__ import annotations

import signal

import numpy as np
import pytest
from conftest import run_cli, wait_until
from test_random_search import resume_equals_uninterrupted, same_run_on_1_and_2_workers
from test_stops import SMALL, rows, stop_and_check
from test_stops import start as start_in_session

from creepture_lab.errors import ConfigError
from creepture_lab.model.config import LabConfig
from creepture_lab.search.cma_es import CMAES, default_population
from creepture_lab.search.interface import make_search

# CMA-ES on both engines; the wave genes' wrapping of the GA and of random sampling does not
# touch the engine, so one engine each
SEARCHES = [(algorithm, encoding, engine) for algorithm, encoding in
            (("cma-es", "direct"), ("cma-es", "wave")) for engine in ("pymunk", "box2d")] + \
    [("ga", "wave", "pymunk"), ("random", "wave", "box2d")]


def _config(**overrides) -> LabConfig:
    return LabConfig().with_overrides({"search.algorithm": "cma-es", "body.segments": 2,
                                       "ga.seed": 4, **overrides})


def test_it_asks_ternary_weights_and_states_on_the_grid_and_keeps_the_best():
    search = make_search(_config(**{"ga.state_grid": 0.001}))
    assert isinstance(search, CMAES)
    assert search.population_size == default_population(16 + 16) == 14
    asked = search.ask()
    assert asked == search.ask()  # asking twice without telling: the same genomes
    weights = np.stack([g.weights for g in asked])
    states = np.stack([g.initial_state for g in asked])
    assert set(np.unique(weights).tolist()) <= {-1, 0, 1} and len(np.unique(weights)) == 3
    assert np.array_equal(np.rint(states * 1000) / 1000, states) and np.abs(states).max() <= 1
    rng = np.random.default_rng(0)
    best = []
    for _ in range(6):
        search.tell(rng.normal(size=len(search.ask())))
        assert (np.diff(search.fitness) <= 0).all()  # the population, best first
        best.append(search.best.fitness)
    assert best == sorted(best) and search.generation == 6 and search.elite_count == 0
    with pytest.raises(ValueError, match="expected 14 fitness values"):
        search.ask()
        search.tell([1.0])


def test_an_invalid_fitness_is_the_worst_and_the_population_grows_with_cma_population():
    search = make_search(_config(**{"search.cma_population": 9}))
    asked = search.ask()
    assert len(asked) == 9
    search.tell([np.nan, *range(8)])
    assert search.fitness[-1] == -np.inf and search.best.fitness == 7.0


def test_settings_that_shape_the_distribution_wait_for_a_new_run():
    search = make_search(_config())
    for key, value in (("search.sigma", 0.5), ("search.cma_population", 30), ("ga.seed", 5),
                       ("search.restart", "best")):
        with pytest.raises(ConfigError, match=f"{key} takes effect on a new run"):
            search.set_config(_config().with_value(key, value))
    restarting = _config(**{"search.restart": "best"})
    with pytest.raises(ConfigError, match="search.stall_generations takes effect on a new run"):
        make_search(restarting).set_config(restarting.with_value("search.stall_generations", 9))
    search.set_config(_config().with_value("ga.generations", 7))  # a longer run is fine
    with pytest.raises(ConfigError, match="a CMA-ES run has none"):
        search.favour([0])


def _stalled(restart: str, generations: int, stall: int = 0) -> CMAES:
    """A 1-segment CMA-ES (12 genes, 40 a generation: it stalls after 19 generations with no
    better genome, or ``stall``) told the same fitnesses every generation: the first
    generation's best is never beaten, and their spread keeps cmaes' own stop away."""
    search = make_search(_config(**{"body.segments": 1, "search.cma_population": 40,
                                    "search.restart": restart,
                                    "search.stall_generations": stall}))
    assert isinstance(search, CMAES) and search._stall_limit == (stall or 10 + 9)
    for _ in range(generations):
        search.tell(-np.arange(len(search.ask()), dtype=float))
    return search


def test_a_stalled_distribution_starts_again_at_a_random_genome_or_the_best():
    first = _stalled("none", 1)._cma.mean
    assert np.array_equal(_stalled("random", 19)._cma.mean, _stalled("none", 19)._cma.mean)
    for restart in ("random", "best"):
        search = _stalled(restart, 20)  # one generation past the limit: a new distribution
        assert search.restarts == 1 and search._stall == 0
        assert not np.allclose(search._cma.mean, first)
    best = _stalled("best", 20)
    genome = best.best.genome  # the generation-1 best: the first fitness 0 was never beaten
    assert np.array_equal(best._cma.mean, np.r_[genome.weights.ravel(), genome.initial_state.ravel()])
    kept = _stalled("none", 40)  # none goes on with the one distribution
    assert kept.restarts == 0 and kept._cma._cma._g == 40


def test_a_longer_stall_test_restarts_later_and_is_the_same_run_until_then():
    assert _stalled("best", 20, stall=30).restarts == 0  # the default's limit has passed
    before = _stalled("best", 30, stall=30)
    assert before.restarts == 0 and before._stall == 30 - 1
    assert np.array_equal(before._cma.mean, _stalled("none", 30)._cma.mean)
    after = _stalled("best", 31, stall=30)
    assert after.restarts == 1 and after._stall == 0
    assert _stalled("best", 62, stall=30).restarts == 2  # and counts afresh from there


@pytest.mark.parametrize("key, value, message", [
    ("search.restart", "ipop", "search.restart must be one of none, random, best"),
    ("search.sigma", 0, r"search.sigma must be in \(0, 2\]"),
    ("search.cma_population", -1, r"search.cma_population must be in \[0, 10000\]"),
    ("search.stall_generations", -1, r"search.stall_generations must be in \[0, 1e\+06\]"),
    ("search.stall_generations", 250, "search.stall_generations says when CMA-ES restarts: "
                                      "it needs search.algorithm cma-es and search.restart"),
    ("search.algorithm", "cmaes", "search.algorithm must be one of ga, map-elites, random, "
                                  "cma-es"),
])
def test_bad_settings_get_one_line(key, value, message):
    with pytest.raises(ConfigError, match=message):
        _config(**{key: value})


def test_bad_flags_get_one_line_from_the_command(tmp_path):
    proc = run_cli("evolve", "--algorithm", "cma-es", "--sigma", "3", "--out", tmp_path / "r")
    assert proc.returncode != 0 and proc.stderr.strip().count("\n") == 0, proc.stderr
    assert "search.sigma must be in (0, 2]" in proc.stderr


@pytest.mark.parametrize("algorithm, encoding, engine", SEARCHES)
def test_a_seed_gives_one_run_on_1_and_2_workers(tmp_path, algorithm, encoding, engine):
    if engine == "box2d":
        pytest.importorskip("Box2D")
    config = tmp_path / "short.yaml"
    config.write_text("fitness: {seconds: 2.0}\nsearch: {cma_population: 8}\n")
    out = same_run_on_1_and_2_workers(tmp_path, (
        "evolve", "--algorithm", algorithm, "--encoding", encoding, "--config", config,
        "--engine", engine, "--segments", 3, "--population", 10, "--elites", 2,
        "--generations", 3, "--seed", 9))
    text = (out / "config.yaml").read_text()
    assert f"algorithm: {algorithm}" in text and f"encoding: {encoding}" in text


@pytest.mark.parametrize("engine", ["pymunk", "box2d"])
@pytest.mark.parametrize("encoding", ["direct", "wave"])
def test_resume_after_sigkill_equals_an_uninterrupted_run(tmp_path, engine, encoding):
    if engine == "box2d":
        pytest.importorskip("Box2D")
    config = tmp_path / "short.yaml"
    config.write_text("fitness: {seconds: 2.0}\n")
    resume_equals_uninterrupted(tmp_path, [
        "evolve", "--algorithm", "cma-es", "--encoding", encoding, "--config", config,
        "--engine", engine, "--segments", "3", "--generations", "8", "--seed", "3",
        "--workers", "2"])


def test_resume_after_sigkill_equals_an_uninterrupted_run_with_restarts(tmp_path):
    # 1 segment, 40 genomes a generation, stalled after 2 generations with no better
    # genome: the distribution starts again, before and after the kill, at a random genome
    # drawn from the run's generator, which the checkpoint must carry with the stall count
    config = tmp_path / "short.yaml"
    config.write_text("fitness: {seconds: 1.0}\nsearch: {cma_population: 40}\n")
    resume_equals_uninterrupted(tmp_path, [
        "evolve", "--algorithm", "cma-es", "--restart", "random", "--stall-generations", "2",
        "--config", config, "--segments", "1", "--generations", "16", "--seed", "3",
        "--workers", "2"])
    restarts = np.load(tmp_path / "killed" / "checkpoint.npz")["restart_state"][0]
    assert restarts >= 2


@pytest.mark.parametrize("engine", ["pymunk", "box2d"])
def test_a_signal_stops_it_cleanly(tmp_path, engine):
    if engine == "box2d":
        pytest.importorskip("Box2D")
    out = tmp_path / "run"
    proc, err = start_in_session(tmp_path, "evolve", "--algorithm", "cma-es", "--engine",
                                 engine, *SMALL, "--generations", "500", "--out", str(out))
    wait_until(lambda: out.exists() and rows(out) >= 2, 120, what="two generations")
    last = stop_and_check(proc, err, signal.SIGTERM)
    assert f"creepture-lab evolve --resume {out}" in last
