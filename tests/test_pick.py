"""`pick`: the run's champion and its last population's best, scored again on fresh jittered
copies; the genome whose worst copy does best is saved, and replays to that score."""

from __future__ import annotations

import json

import numpy as np
import pytest
from conftest import assert_clean_error, main_cli

from creepture_lab import (
    Evolution,
    LabConfig,
    LocalEvaluator,
    ProcessEvaluator,
    RunLock,
    load_genome,
    pick_config,
    pick_sturdiest,
    save_pick,
    simulate,
)

SMALL = {"body.segments": 2, "ga.population": 10, "ga.elites": 4, "ga.seed": 3,
         "ga.generations": 3, "fitness.seconds": 3.0}


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("pick") / "run"
    with Evolution(LabConfig().with_overrides(SMALL), LocalEvaluator(), out) as evolution:
        evolution.run()
        champion = evolution.best
        population = evolution.population()
    return out, champion, population


def test_the_pick_scores_the_champion_and_the_best_of_the_last_population(run):
    out, champion, population = run
    found = pick_sturdiest(out, LocalEvaluator(), candidates=4, copies=3, seed=7)
    assert found.candidates[0].source == "champion"
    assert found.candidates[0].genome == champion.genome
    assert found.candidates[0].run_fitness == champion.fitness
    # then the 4 best distinct genomes of the last population (an elite and its unchanged
    # children are one genome), in the order of their run fitness
    distinct: list = []
    for rank in range(len(population.fitness)):
        genome = population.genome(rank)
        if not any(genome == g for g in [champion.genome, *distinct]):
            distinct.append(genome)
    assert [c.genome for c in found.candidates[1:]] == distinct[:4]
    # each score is the worst of the genome's own walk and 3 copies drawn with seed 7
    config = LabConfig().with_overrides(SMALL)
    for c in found.candidates:
        walks = simulate([c.genome, *c.genome.jittered(config.fitness.jitter, 3, 7)],
                         config)
        assert c.evaluation.fitness == min(w.fitness for w in walks)
    scores = [c.evaluation.fitness for c in found.candidates]
    assert found.chosen == int(np.argmax(scores))


def test_the_picked_file_replays_to_its_score_and_names_the_copies(run, tmp_path):
    out, _, _ = run
    found = pick_sturdiest(out, LocalEvaluator(), candidates=4, copies=3, seed=7)
    path = save_pick(found, out, tmp_path / "picked.yaml")
    saved = load_genome(path)
    assert saved.genome == found.picked.genome
    assert saved.config == pick_config(LabConfig().with_overrides(SMALL), 3, 7)
    assert saved.config.fitness.jitters == 3 and saved.config.fitness.jitter_seed == 7
    assert simulate([saved.genome], saved.config)[0].fitness == saved.result["fitness"]


def test_the_pick_is_the_same_in_worker_processes(run):
    out, _, _ = run
    alone = pick_sturdiest(out, LocalEvaluator(), candidates=4, copies=3)
    with ProcessEvaluator(2) as pool:
        split = pick_sturdiest(out, pool, candidates=4, copies=3)
    assert [c.evaluation.fitness for c in split.candidates] == \
        [c.evaluation.fitness for c in alone.candidates]
    assert split.chosen == alone.chosen


def test_pick_on_the_command_line_writes_picked_yaml_and_reports_json(run, tmp_path):
    out, _, _ = run
    target = tmp_path / "chosen.yaml"
    proc = main_cli("pick", out, "--candidates", 3, "--copies", 2, "--workers", 1,
                    "--out", target, "--json")
    assert proc.returncode == 0, proc.stderr
    report = json.loads(proc.stdout)
    assert report["file"] == str(target) and report["candidates"][0]["source"] == "champion"
    picked = [c for c in report["candidates"] if c["source"] == report["picked"]][0]
    assert picked["fitness"] == max(c["fitness"] for c in report["candidates"])
    assert load_genome(target).result["fitness"] == picked["fitness"]
    assert not (out / "picked.yaml").exists()  # --out: the run directory is left alone


def test_pick_refuses_in_one_line(run, tmp_path):
    out, _, _ = run
    assert_clean_error(main_cli("pick", tmp_path / "nowhere"), "not a run directory")
    bare = tmp_path / "bare"
    bare.mkdir()
    (bare / "config.yaml").write_text(LabConfig().to_yaml())
    assert_clean_error(main_cli("pick", bare, "--workers", 1), "no checkpoint.npz")
    assert_clean_error(main_cli("pick", out, "--copies", 0), "--copies")
    lock = RunLock(out)
    lock.acquire()
    try:
        assert_clean_error(main_cli("pick", out, "--workers", 1), "being written")
    finally:
        lock.release()


def test_pick_refuses_a_map_elites_run(tmp_path):
    config = LabConfig().with_overrides({**SMALL, "search.algorithm": "map-elites",
                                         "search.batch": 6, "search.initial": 6,
                                         "ga.generations": 1})
    with Evolution(config, LocalEvaluator(), tmp_path / "qd") as evolution:
        evolution.run()
    assert_clean_error(main_cli("pick", tmp_path / "qd", "--workers", 1), "map-elites")


def test_pick_reads_a_cma_es_run(tmp_path):
    config = LabConfig().with_overrides({**SMALL, "search.algorithm": "cma-es",
                                         "ga.generations": 2})
    with Evolution(config, LocalEvaluator(), tmp_path / "cma") as evolution:
        evolution.run()
        champion = evolution.best
    found = pick_sturdiest(tmp_path / "cma", LocalEvaluator(), candidates=3, copies=2)
    assert found.candidates[0].genome == champion.genome and len(found.candidates) >= 2
    assert found.generation == 2


def test_pick_refuses_a_wave_gene_run_before_its_switch_and_reads_it_after(tmp_path):
    # at 2 segments wave genes have the body's shape: only the switch tells them apart
    config = LabConfig().with_overrides({**SMALL, "genome.encoding": "wave",
                                         "genome.switch_after": 2, "ga.generations": 1})
    with Evolution(config, LocalEvaluator(), tmp_path / "wave") as evolution:
        evolution.run()
    assert_clean_error(main_cli("pick", tmp_path / "wave", "--workers", 1), "wave-gene run")
    switched = config.with_overrides({"ga.generations": 3})
    with Evolution(switched, LocalEvaluator(), tmp_path / "hybrid") as evolution:
        evolution.run()
        champion = evolution.best
    found = pick_sturdiest(tmp_path / "hybrid", LocalEvaluator(), candidates=2, copies=1)
    assert found.generation == 3 and found.candidates[0].genome == champion.genome
