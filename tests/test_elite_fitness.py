"""ga.elite_fitness: with a fitness drawn each generation (here the robust fitness' copies,
fitness.jitter_draw random) the elites are scored again; ``worst`` keeps the worst of all
their scores, so a lucky draw keeps neither an elite nor the best."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import assert_clean_error, main_cli
from test_random_search import resume_of_a_small_ga_run

from creepture_lab.model.config import LabConfig
from creepture_lab.model.genome import SavedGenome
from creepture_lab.model.simulation import simulate
from creepture_lab.search.ga import GeneticAlgorithm

DRAWN = {"body.segments": 2, "ga.population": 8, "ga.elites": 3, "ga.seed": 4,
         "fitness.seconds": 2.0, "fitness.jitters": 1, "fitness.jitter_draw": "random"}


def _ga(mode: str) -> GeneticAlgorithm:
    return GeneticAlgorithm(LabConfig().with_overrides({**DRAWN, "ga.elite_fitness": mode}))


def _rescored(mode: str) -> tuple[GeneticAlgorithm, np.ndarray]:
    """Two generations told by hand: the second scores the carried elites 50 lower, 50
    higher and 50 lower again than the first (ranks 0, 1, 2), the children 0 to 4."""
    ga = _ga(mode)
    ga.tell([100.0 - 10 * i for i in range(len(ga.ask()))])  # ranks 0.. score 100, 90, ...
    asked = ga.ask()
    assert len(asked) == 8 and ga.lineage.carried[:3].all()  # the elites are asked again
    told = np.array([50.0, 140.0, 30.0, 0.0, 1.0, 2.0, 3.0, 4.0])
    ga.tell(told)
    return ga, told


def test_worst_keeps_the_lower_of_an_elites_scores_and_the_best_falls_with_it():
    ga, _ = _rescored("worst")
    # ranks 0, 1, 2 scored 100, 90, 80, then 50, 140, 30: they keep 50, 90, 30
    assert sorted(ga.fitness.tolist(), reverse=True)[:3] == [90.0, 50.0, 30.0]
    assert ga.best is not None and ga.best.fitness == 90.0  # the old best fell to 50
    assert ga.best.draw is not None and ga.best.draw["fitness.jitter_seed"] > 0


def test_latest_takes_the_new_scores_and_keeps_the_best_ever():
    ga, told = _rescored("latest")
    assert ga.fitness.tolist() == sorted(told.tolist(), reverse=True)  # 140 for the lucky one
    assert ga.best is not None and ga.best.fitness == 140.0 and ga.best.draw is None


def test_the_best_file_replays_to_its_stored_fitness(tmp_path):
    from creepture_lab.runs.evaluation import LocalEvaluator
    from creepture_lab.runs.run import Evolution

    config = LabConfig().with_overrides({**DRAWN, "ga.elite_fitness": "worst",
                                         "ga.generations": 5})
    scores = []
    with Evolution(config, LocalEvaluator(), tmp_path / "run") as run:
        for _ in range(5):
            run.step()
            scores.append(run.best.fitness)
        kept = SavedGenome.from_yaml(run.best_yaml())
        last_draw = run.search.evaluation_config.fitness.jitter_seed
    # scored under the draw of the generation that gave its (worst) score, an earlier one's
    assert kept.config.fitness.jitter_draw == "fixed" and kept.config.fitness.jitter_seed > 0
    assert kept.config.fitness.jitter_seed != last_draw and kept.result["generation"] < 5
    assert simulate([kept.genome], kept.config)[0].fitness == kept.result["fitness"]
    assert kept.result["fitness"] == scores[-1]


@pytest.mark.parametrize("engine", ["pymunk", "box2d"])
def test_resume_after_sigkill_equals_an_uninterrupted_run(tmp_path, engine):
    resume_of_a_small_ga_run(tmp_path, engine, "ga: {elite_fitness: worst}\n"
                             "fitness: {seconds: 2.0, jitters: 1, jitter_draw: random}\n")


def test_a_bad_value_is_one_line(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("ga: {elite_fitness: best}\n")
    assert_clean_error(main_cli("evolve", "--config", bad, "--out", tmp_path / "r"),
                       "ga.elite_fitness must be one of")
