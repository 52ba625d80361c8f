"""fitness.jitters_from: the robust fitness' copies count only from a later generation on.
Before it a run is the plain run of its seed; at it every member is scored again with the
copies and the best starts afresh, so the run's best file is one scored with them."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import assert_clean_error, main_cli
from test_random_search import resume_of_a_small_ga_run

from creepture_lab.model.config import LabConfig
from creepture_lab.model.genome import SavedGenome
from creepture_lab.model.simulation import simulate
from creepture_lab.runs.evaluation import LocalEvaluator
from creepture_lab.runs.run import Evolution
from creepture_lab.search.ga import GeneticAlgorithm

LATE = {"body.segments": 2, "ga.population": 8, "ga.elites": 3, "ga.seed": 4,
        "fitness.seconds": 2.0, "fitness.jitters": 1, "fitness.jitter_draw": "random",
        "fitness.jitters_from": 3}


def test_plain_generations_keep_their_elites_and_the_first_with_copies_scores_all_again():
    ga = GeneticAlgorithm(LabConfig().with_overrides(LATE))
    asked, copies, bests = [], [], []
    for g in range(4):
        genomes = ga.ask()
        asked.append(len(genomes))
        copies.append(ga.evaluation_config.fitness.jitters)
        # generation 3 (the first with copies) scores everyone 50 lower
        ga.tell([100.0 - 10 * i - 50 * (g == 2) for i in range(len(genomes))])
        assert ga.best is not None
        bests.append((ga.best.generation, ga.best.fitness))
    assert copies == [0, 0, 1, 1]
    assert asked == [8, 5, 8, 8]  # the elites kept while plain; all again once drawn
    # the plain 100 does not stay the best once the copies count
    assert bests == [(1, 100.0), (1, 100.0), (3, 50.0), (4, 100.0)]
    assert ga.best.draw is not None and ga.best.draw["fitness.jitter_seed"] > 0


def _run(config: LabConfig, path, generations: int) -> Evolution:
    run = Evolution(config, LocalEvaluator(), path)
    for _ in range(generations):
        run.step()
    return run


def test_before_the_copies_a_run_is_its_seeds_plain_run_and_its_best_replays(tmp_path):
    late = LabConfig().with_overrides({**LATE, "ga.generations": 5})
    plain = late.with_overrides({"fitness.jitters": 0, "fitness.jitters_from": 0})
    with _run(late, tmp_path / "late", 5) as run, _run(plain, tmp_path / "plain", 5) as base:
        ours = [h.best_fitness for h in run.history]
        theirs = [h.best_fitness for h in base.history]
        assert ours[:2] == theirs[:2] and ours[2:] != theirs[2:]
        assert [h.evaluations for h in run.history][:2] == [h.evaluations
                                                             for h in base.history][:2]
        kept = SavedGenome.from_yaml(run.best_yaml())
    # scored with a copy, under the draw of its generation (3 or later)
    assert kept.config.fitness.jitters == 1 and kept.config.fitness.jitter_seed > 0
    assert kept.result["generation"] >= 3
    assert simulate([kept.genome], kept.config)[0].fitness == kept.result["fitness"]


def test_a_run_stopped_before_the_copies_keeps_a_plain_best_that_replays(tmp_path):
    with _run(LabConfig().with_overrides(LATE), tmp_path / "run", 2) as run:
        kept = SavedGenome.from_yaml(run.best_yaml())
    assert (kept.config.fitness.jitters, kept.config.fitness.jitters_from) == (0, 0)
    assert simulate([kept.genome], kept.config)[0].fitness == kept.result["fitness"]
    assert np.isfinite(kept.result["fitness"])


@pytest.mark.parametrize("engine", ["pymunk", "box2d"])
def test_resume_after_sigkill_equals_an_uninterrupted_run(tmp_path, engine):
    resume_of_a_small_ga_run(tmp_path, engine, "fitness: {seconds: 2.0, jitters: 1, "
                             "jitter_draw: random, jitters_from: 4}\n")


def test_a_best_scored_with_late_copies_replays_jittered(tmp_path):
    # replay --jitter and the spread take the copies off its config (fitness.jitters 0)
    with _run(LabConfig().with_overrides(LATE), tmp_path / "run", 4) as run:
        text = run.best_yaml()
    assert text is not None and SavedGenome.from_yaml(text).config.fitness.jitters_from == 3
    path = tmp_path / "best.yaml"
    path.write_text(text)
    done = main_cli("replay", path, "--jitter", "1e-9", "--repeats", "2")
    assert done.returncode == 0 and "spread" in done.stdout, done.stderr


@pytest.mark.parametrize(("text", "fragment"), [
    ("fitness: {jitters: 2, jitters_from: 10}\nsearch: {algorithm: cma-es}\n",
     "search.algorithm ga"),
    ("fitness: {jitters: 2, jitters_from: -1}\n", "fitness.jitters_from")])
def test_a_bad_setting_is_one_line(tmp_path, text, fragment):
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    assert_clean_error(main_cli("evolve", "--config", bad, "--out", tmp_path / "r"), fragment)
