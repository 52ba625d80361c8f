"""search.algorithm: random, the baseline (search/random.py): random sampling with the
GA's guarantees (a seed gives one run on 1 or 2 workers and either engine; a resume after
SIGKILL equals the uninterrupted run; a clean stop)."""

from __future__ import annotations

import signal

import numpy as np
import pytest
from conftest import main_cli, run_cli, wait_until
from test_faults import checkpoints_seen, fitness_columns, kill_all, start
from test_stops import SMALL, rows, stop_and_check
from test_stops import start as start_in_session

from creepture_lab.model.config import LabConfig
from creepture_lab.search.ga import GeneticAlgorithm
from creepture_lab.search.interface import make_search
from creepture_lab.search.random import RandomSearch


def _tell_random(search, rng) -> None:
    asked = search.ask()
    search.tell(rng.normal(size=len(asked)))


def test_it_keeps_the_elites_and_draws_the_rest_as_the_first_generation_is_drawn():
    config = LabConfig().with_overrides({"search.algorithm": "random", "body.segments": 2,
                                         "ga.population": 10, "ga.elites": 3, "ga.seed": 4})
    search = make_search(config)
    assert isinstance(search, RandomSearch)
    ga = GeneticAlgorithm(config)
    first = search.ask()
    assert first == ga.ask()  # the same seed: the GA's random first generation
    rng = np.random.default_rng(0)
    search.tell(rng.normal(size=10))
    best = [search.best.fitness]
    elites = [(search.weights[i].copy(), search.states[i].copy()) for i in range(3)]
    fresh = search.ask()
    assert len(fresh) == 7  # population - elites: the elites' fitness is known
    assert all(not any(np.array_equal(g.weights, w) and np.array_equal(g.initial_state, s)
                       for w, s in elites) for g in fresh)
    assert all(np.array_equal(search.weights[i], w) for i, (w, _) in enumerate(elites))
    assert search.lineage.carried[:3].all() and (search.lineage.parent[3:] == -1).all()
    states = np.stack([g.initial_state for g in fresh])
    assert states.min() >= -1 and states.max() <= 1 and {-1, 0, 1} >= set(
        np.unique(np.stack([g.weights for g in fresh])).tolist())
    search.tell(rng.normal(size=7))
    for _ in range(5):
        _tell_random(search, rng)
        best.append(search.best.fitness)
    assert best == sorted(best)  # the best so far never gets worse


@pytest.mark.parametrize("engine", ["pymunk", "box2d"])
def test_a_seed_gives_one_run_on_1_and_2_workers(tmp_path, engine):
    if engine == "box2d":
        pytest.importorskip("Box2D")
    config = tmp_path / "short.yaml"
    config.write_text("fitness: {seconds: 3.0}\n")
    out = same_run_on_1_and_2_workers(tmp_path, (
        "evolve", "--algorithm", "random", "--config", config, "--engine", engine,
        "--segments", 2, "--population", 12, "--elites", 2, "--generations", 3, "--seed", 9))
    assert "algorithm: random" in (out / "config.yaml").read_text()


def same_run_on_1_and_2_workers(tmp_path, args):
    """Run ``args`` on 1 and on 2 workers: the same history and best.yaml, which replays
    to its stored fitness. Returns the first run's directory."""
    outs = []
    for workers in (1, 2):
        out = tmp_path / f"w{workers}"
        proc = run_cli(*args, "--workers", workers, "--out", out)
        assert proc.returncode == 0, proc.stderr
        outs.append(out)
    assert fitness_columns(outs[0]) == fitness_columns(outs[1])
    assert (outs[0] / "best.yaml").read_text() == (outs[1] / "best.yaml").read_text()
    proc = run_cli("replay", outs[0] / "best.yaml")
    assert proc.returncode == 0 and "DIFFERS" not in proc.stdout, proc.stdout
    return outs[0]


def resume_equals_uninterrupted(tmp_path, args) -> None:
    """Run ``evolve args`` whole, and again SIGKILLed after 3 checkpoints then resumed on 1
    worker: the same history and best.yaml, byte for byte."""
    reference = tmp_path / "reference"
    done = main_cli(*args, "--out", reference)
    assert done.returncode == 0, done.stderr
    out = tmp_path / "killed"
    proc = start([*args, "--out", str(out)])
    checkpoints_seen(out, 3)
    kill_all(proc)
    proc = start(["evolve", "--resume", str(out), "--workers", "1"])
    assert proc.wait(timeout=300) == 0, proc.stderr.read()
    assert fitness_columns(out) == fitness_columns(reference)
    assert (out / "best.yaml").read_bytes() == (reference / "best.yaml").read_bytes()


def resume_of_a_small_ga_run(tmp_path, engine: str, config_text: str) -> None:
    """``resume_equals_uninterrupted`` for 8 generations of 10 on ``engine`` under a config
    file holding ``config_text``."""
    if engine == "box2d":
        pytest.importorskip("Box2D")
    config = tmp_path / "config.yaml"
    config.write_text(config_text)
    resume_equals_uninterrupted(tmp_path, [
        "evolve", "--config", config, "--engine", engine, "--segments", "2",
        "--population", "10", "--elites", "3", "--generations", "8", "--seed", "3",
        "--workers", "2"])


def test_resume_after_sigkill_equals_an_uninterrupted_run(tmp_path):
    config = tmp_path / "short.yaml"
    config.write_text("fitness: {seconds: 3.0}\n")
    resume_equals_uninterrupted(tmp_path, [
        "evolve", "--algorithm", "random", "--config", config, "--segments", "2",
        "--population", "16", "--elites", "4", "--generations", "8", "--seed", "3",
        "--workers", "2"])


def test_a_signal_stops_it_cleanly(tmp_path):
    out = tmp_path / "run"
    proc, err = start_in_session(tmp_path, "evolve", "--algorithm", "random", *SMALL,
                                 "--generations", "500", "--out", str(out))
    wait_until(lambda: out.exists() and rows(out) >= 2, 120, what="two generations")
    last = stop_and_check(proc, err, signal.SIGTERM)
    assert f"creepture-lab evolve --resume {out}" in last
