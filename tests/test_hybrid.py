"""genome.switch_after (search/hybrid.py): the GA on wave genes, then on direct genes from
the whole expanded population (or, with switch_from best, from fresh genomes and the wave
best), with the GA's guarantees: a seed gives one run on 1 or 2
workers, a resume after SIGKILL (before or after the switch) equals the uninterrupted run
on either engine, one-line errors."""

from __future__ import annotations

import json

import numpy as np
import pytest
from conftest import main_cli
from test_random_search import resume_equals_uninterrupted, same_run_on_1_and_2_workers

from creepture_lab.errors import ConfigError, GenomeError
from creepture_lab.model import encoding
from creepture_lab.model.config import LabConfig
from creepture_lab.model.genome import Genome, load_genome
from creepture_lab.runs.evaluation import LocalEvaluator
from creepture_lab.runs.run import Evolution, read_history
from creepture_lab.search.interface import make_search


def _config(**overrides) -> LabConfig:
    return LabConfig().with_overrides({"body.segments": 4, "ga.population": 12,
                                       "ga.elites": 3, "ga.seed": 7,
                                       "genome.encoding": "wave", **overrides})


def _is_wave(weights: np.ndarray, states: np.ndarray) -> bool:
    try:
        encoding.genes(Genome(weights, states))
    except GenomeError:
        return False
    return True


def test_before_the_switch_it_is_the_wave_ga_then_it_breeds_the_whole_genomes():
    hybrid, wave = make_search(_config(**{"genome.switch_after": 3})), make_search(_config())
    rng = np.random.default_rng(0)
    for _ in range(3):
        asked = hybrid.ask()
        assert asked == wave.ask()
        fitness = rng.normal(size=len(asked))
        hybrid.tell(fitness)
        wave.tell(fitness)
    # switched: the same population, fitness and best, as whole genomes; nothing to evaluate
    assert np.array_equal(hybrid.weights, wave.weights)
    assert np.array_equal(hybrid.states, wave.states)
    assert np.array_equal(hybrid.fitness, wave.fitness)
    assert hybrid.best is not None and hybrid.best.genome == wave.best.genome
    asked = hybrid.ask()
    assert len(asked) == 12 - 3  # the elites keep their fitness
    assert asked != wave.ask()
    assert not all(_is_wave(g.weights, g.initial_state) for g in asked)
    assert all(_is_wave(w, s) for w, s in zip(wave.weights, wave.states))
    assert hybrid.generation == 3


def test_from_the_best_the_direct_genes_start_from_fresh_genomes_and_the_wave_best():
    config = _config(**{"genome.switch_after": 2, "genome.switch_from": "best"})
    hybrid, carried = make_search(config), make_search(
        config.with_value("genome.switch_from", "population"))
    rng = np.random.default_rng(1)
    for _ in range(2):
        fitness = rng.normal(size=len(hybrid.ask()))
        assert hybrid.ask() == carried.ask()
        hybrid.tell(fitness)
        carried.tell(fitness)
    best = hybrid.best
    assert best is not None and best.fitness == hybrid.fitness[0]
    asked = hybrid.ask()
    assert len(asked) == 12 - 1  # all but the best, whose fitness is known
    assert best.genome not in asked
    assert not any(_is_wave(g.weights, g.initial_state) for g in asked)
    # fresh genomes, not children of the wave population (which the carried run breeds)
    assert not any(np.array_equal(g.weights, w) for g in asked for w in carried.weights)
    hybrid.tell(np.full(len(asked), -100.0))
    assert hybrid.best.genome == best.genome and hybrid.fitness[0] == best.fitness
    assert len(hybrid.ask()) == 12 - 3  # then the GA as ever: the elites keep theirs


def test_from_the_best_favourites_chosen_at_the_switch_join_the_best():
    hybrid = make_search(_config(**{"genome.switch_after": 1, "genome.switch_from": "best"}))
    assert len(hybrid.ask()) == 12
    hybrid.tell(6.0 - np.arange(12.0))  # rank r has fitness 6 - r
    chosen = [Genome(hybrid.weights[r], hybrid.states[r]) for r in (0, 4, 7)]
    hybrid.favour([4, 7])
    asked = hybrid.ask()
    assert len(asked) == 12 - 3 and not any(g in asked for g in chosen)
    kept = [Genome(w, s) for w, s in zip(hybrid.weights[:3], hybrid.states[:3])]
    assert kept == chosen and hybrid.fitness[:3].tolist() == [6.0, 2.0, -1.0]
    assert hybrid.lineage.favourite[:3].tolist() == [False, True, True]
    hybrid.tell(np.full(len(asked), -100.0))
    assert hybrid.fitness[:3].tolist() == [6.0, 2.0, -1.0]  # carried, never evaluated again
    assert len(hybrid.ask()) == 12 - 3  # and no favourite left over for the next breeding


def test_from_the_best_a_resume_from_the_switchs_checkpoint_equals_the_whole_run(tmp_path):
    config = _config(**{"body.segments": 3, "ga.population": 8, "ga.elites": 2,
                        "fitness.seconds": 1.0, "ga.generations": 4,
                        "genome.switch_after": 2, "genome.switch_from": "best"})
    with Evolution(config, LocalEvaluator(), tmp_path / "whole") as run:
        for _ in range(4):
            run.step()
    with Evolution(config, LocalEvaluator(), tmp_path / "cut") as run:
        run.step()
        run.step()  # the switch: its checkpoint holds the population before the redraw
    with Evolution.resume(tmp_path / "cut", LocalEvaluator()) as run:
        run.step()
        run.step()
    whole, cut = (read_history(tmp_path / d / "history.csv") for d in ("whole", "cut"))
    assert [r.evaluations for r in cut] == [8, 14, 21, 27]  # the redraw: 7 new genomes
    assert [(r.best_fitness, r.mean_fitness) for r in cut] == \
        [(r.best_fitness, r.mean_fitness) for r in whole]
    assert (tmp_path / "cut" / "best.yaml").read_text() == \
        (tmp_path / "whole" / "best.yaml").read_text()


def test_with_patience_it_switches_once_the_wave_best_stalls():
    config = _config(**{"genome.switch_after": 50, "genome.switch_patience": 2})
    hybrid, fixed = make_search(config), make_search(
        config.with_value("genome.switch_patience", 0))
    for generation, top in enumerate([1.0, 3.0, 2.0, 2.5], 1):  # the best stalls after 2
        fitness = np.linspace(top - 10.0, top, len(hybrid.ask()))
        assert hybrid.ask() == fixed.ask()
        hybrid.tell(fitness)
        fixed.tell(fitness)
        assert hybrid.switched_at == (-1 if generation < 4 else 4)  # 4 - 2 >= patience
    assert fixed.switched_at == -1 and hybrid.ask() != fixed.ask()
    assert not all(_is_wave(g.weights, g.initial_state) for g in hybrid.ask())


def test_with_patience_a_resume_equals_the_whole_run(tmp_path):
    config = _config(**{"body.segments": 3, "ga.population": 8, "ga.elites": 2,
                        "fitness.seconds": 1.0, "ga.generations": 6,
                        "genome.switch_after": 50, "genome.switch_patience": 1,
                        "genome.switch_from": "best"})
    with Evolution(config, LocalEvaluator(), tmp_path / "whole") as run:
        for _ in range(6):
            run.step()
        switched = run.search.switched_at
    assert 0 < switched < 5  # by patience, with steps to go
    with Evolution(config, LocalEvaluator(), tmp_path / "cut") as run:
        for _ in range(switched):
            run.step()  # the switch's checkpoint: its fresh population still to draw
    with Evolution.resume(tmp_path / "cut", LocalEvaluator()) as run:
        assert run.search.switched_at == switched
        for _ in range(6 - switched):
            run.step()
    whole, cut = (read_history(tmp_path / d / "history.csv") for d in ("whole", "cut"))
    assert [(r.evaluations, r.best_fitness, r.mean_fitness) for r in cut] == \
        [(r.evaluations, r.best_fitness, r.mean_fitness) for r in whole]
    assert (tmp_path / "cut" / "best.yaml").read_text() == \
        (tmp_path / "whole" / "best.yaml").read_text()


@pytest.mark.parametrize("engine", ["pymunk", "box2d"])
def test_a_seed_gives_one_run_on_1_and_2_workers(tmp_path, engine):
    if engine == "box2d":
        pytest.importorskip("Box2D")
    config = tmp_path / "short.yaml"
    config.write_text("fitness: {seconds: 2.0}\n")
    out = same_run_on_1_and_2_workers(tmp_path, (
        "evolve", "--encoding", "wave", "--switch-after", 1, "--config", config,
        "--engine", engine, "--segments", 3, "--population", 10, "--elites", 2,
        "--generations", 3, "--seed", 9))
    saved = load_genome(out / "best.yaml")
    assert (saved.config.genome.encoding, saved.config.genome.switch_after) == ("wave", 1)


@pytest.mark.parametrize("engine, switch, algorithm", [
    ("pymunk", 2, "ga"), ("box2d", 2, "ga"), ("pymunk", 6, "ga"), ("pymunk", 2, "cma-es"),
    ("box2d", 2, "cma-es")])
def test_resume_after_sigkill_equals_an_uninterrupted_run(tmp_path, engine, switch, algorithm):
    # killed after 3 or more checkpoints: after the switch at 2, mostly before it at 6
    if engine == "box2d":
        pytest.importorskip("Box2D")
    config = tmp_path / "short.yaml"
    config.write_text("fitness: {seconds: 2.0}\n")
    search = ["--population", "10", "--elites", "3"] if algorithm == "ga" else \
        ["--algorithm", "cma-es", "--restart", "random"]  # its restarts draw from the run's
    resume_equals_uninterrupted(tmp_path, [
        "evolve", "--encoding", "wave", "--switch-after", str(switch), *search, "--config",
        config, "--engine", engine, "--segments", "3", "--generations", "8", "--seed", "3",
        "--workers", "2"])
    checkpoint = np.load(tmp_path / "killed" / "checkpoint.npz")
    assert checkpoint["weights"].shape[1:] == (6, 6)  # the direct search's whole genomes
    assert int(checkpoint["hybrid_switched_at"]) == switch
    # the run's generator where the uninterrupted run left it
    reference = np.load(tmp_path / "reference" / "checkpoint.npz")
    assert json.loads(str(checkpoint["meta"]))["rng"] == json.loads(str(reference["meta"]))["rng"]


def test_with_cma_es_the_direct_distribution_starts_at_the_wave_best():
    from creepture_lab.search.cma_es import CMAES, _genes_of, default_population

    config = _config(**{"search.algorithm": "cma-es", "genome.switch_after": 2})
    hybrid, wave = make_search(config), make_search(config.with_value("genome.switch_after", 0))
    rng = np.random.default_rng(2)
    for _ in range(2):
        asked = hybrid.ask()
        assert asked == wave.ask() and len(asked) == default_population(32)
        fitness = rng.normal(size=len(asked))
        hybrid.tell(fitness)
        wave.tell(fitness)
    best = hybrid.best
    assert best is not None and best.genome == wave.best.genome
    direct = hybrid.direct
    assert isinstance(direct, CMAES) and hybrid.switched_at == 2
    assert np.array_equal(direct._cma._cma._mean, _genes_of(best.genome))  # at the wave best
    asked = hybrid.ask()
    assert len(asked) == default_population(8 * 8 + 4 * 8)  # whole genomes, a new lambda
    assert not all(_is_wave(g.weights, g.initial_state) for g in asked)
    hybrid.tell(np.full(len(asked), -100.0))
    assert hybrid.best is best and hybrid.generation == 3


@pytest.mark.parametrize("switch_sigma, step", [(0.0, 0.3), (0.1, 0.1)])
def test_with_cma_es_the_direct_step_is_switch_sigma_or_sigma(switch_sigma, step):
    config = _config(**{"search.algorithm": "cma-es", "genome.switch_after": 1,
                        "genome.switch_sigma": switch_sigma})
    hybrid = make_search(config)
    asked = hybrid.ask()
    hybrid.tell(np.arange(len(asked), dtype=float))
    assert hybrid.direct is not None and hybrid.direct._cma._cma._sigma == step
    assert hybrid.direct.config.search.sigma == step and config.search.sigma == 0.3


@pytest.mark.parametrize("overrides", [
    {"genome.switch_after": 5},
    {"genome.switch_after": 5, "genome.encoding": "wave", "search.algorithm": "random"}])
def test_it_needs_wave_genes_and_the_ga_or_cma_es(overrides):
    with pytest.raises(ConfigError, match="needs genome.encoding wave and search.algorithm ga "
                                          "or cma-es"):
        LabConfig().with_overrides(overrides)


def test_bad_flags_get_one_line(tmp_path):
    for args, message in [
            (["--switch-after", "3"], "needs genome.encoding wave"),
            (["--encoding", "wave", "--switch-after", "-1"],
             "genome.switch_after must be in [0, 1e+06]"),
            (["--encoding", "wave", "--switch-after", "3", "--switch-from", "worst"],
             "invalid choice: 'worst'"),
            (["--encoding", "wave", "--switch-patience", "3"], "needs genome.switch_after"),
            (["--encoding", "wave", "--switch-after", "3", "--switch-patience", "-2"],
             "genome.switch_patience must be in"),
            (["--encoding", "wave", "--switch-after", "3", "--switch-sigma", "0.1"],
             "needs genome.switch_after and search.algorithm cma-es"),
            (["--algorithm", "cma-es", "--encoding", "wave", "--switch-after", "3",
              "--switch-sigma", "3"], "genome.switch_sigma must be in")]:
        proc = main_cli("evolve", *args, "--out", tmp_path / "r")
        assert proc.returncode != 0 and message in proc.stderr, proc.stderr
        assert proc.stderr.strip().count("\n") == 0, proc.stderr
