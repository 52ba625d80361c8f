"""Map-elites with CMA-MAE (search.emitter: cma-mae): the threshold rule by hand, ranking
and restarts, the same map on 1 and 2 workers and either engine, a resume after SIGKILL equal
to the uninterrupted run on either engine, a clean stop, a switch mid-run, one-line errors."""

from __future__ import annotations

import signal

import numpy as np
import pytest
from conftest import wait_until
from test_qd import one_line_error, same_map_on_1_and_2_workers, small
from test_random_search import resume_equals_uninterrupted
from test_stops import SMALL, rows, stop_and_check
from test_stops import start as start_in_session

import creepture_lab as cl
from creepture_lab.errors import ConfigError
from creepture_lab.search.cma_mae import ThresholdEmitters, batch_thresholds, shares

pytest.importorskip("ribs")


def mae(**overrides: object) -> cl.LabConfig:
    return small(**{"search.emitter": "cma-mae", "search.emitters": 2, **overrides})


def test_a_cell_beaten_k_times_moves_by_the_batch_rule():
    thresholds = np.array([-100.0, 5.0, 5.0])
    cells = np.array([0, 0, 1, 2, -1])
    fitness = np.array([10.0, 20.0, 4.0, 6.0, 50.0])  # cell 1 not beaten; -1: broken
    out = batch_thresholds(thresholds, cells, fitness, 0.5)
    # cell 0: k = 2, (1 - a)^2 = 0.25: 0.25 * -100 + 0.75 * 15; cell 2: 0.5 * 5 + 0.5 * 6
    assert out.tolist() == [-25.0 + 11.25, 5.0, 5.5]
    assert batch_thresholds(thresholds, cells, fitness, 1.0).tolist() == [15.0, 5.0, 6.0]
    assert shares(70, 5) == [14] * 5 and shares(8, 3) == [3, 3, 2]


def test_instances_rank_by_improvement_and_restart_when_nothing_improves():
    config = mae(**{"body.segments": 1, "search.batch": 8})
    emitters = ThresholdEmitters(config, np.random.default_rng(0), 4)
    elites = np.zeros((3, 4 + 4))
    rows = emitters.ask(elites)
    assert rows.shape == (8, 8) and set(np.unique(rows[:, :4])) <= {-1.0, 0.0, 1.0}
    first = emitters.instances[1]
    # the first instance's genomes beat their cells, the second's all fall below them
    emitters.thresholds[:] = [0.0, 0.0, 50.0, 50.0]
    emitters.tell(np.array([0, 1, 0, -1, 2, 3, 2, 3]),
                  np.array([3.0, 1.0, 2.0, 99.0, 9.0, 8.0, 7.0, 6.0]), elites)
    assert emitters.restarts == 1 and emitters.instances[1] is not first
    assert emitters.thresholds[0] == pytest.approx((1 - 0.9 ** 2) * 2.5)  # alpha 0.1
    assert emitters.thresholds[2:].tolist() == [50.0, 50.0]


def test_with_patience_an_instance_restarts_after_that_many_idle_generations():
    config = mae(**{"body.segments": 1, "search.batch": 8, "search.patience": 2})
    emitters = ThresholdEmitters(config, np.random.default_rng(0), 4)
    elites = np.zeros((3, 8))
    emitters.thresholds[:] = 50.0  # nothing beats them
    for generation, restarts in ((1, 0), (2, 2), (3, 2), (4, 4)):
        emitters.ask(elites)
        emitters.tell(np.zeros(8, dtype=np.int64), np.zeros(8), elites)
        assert emitters.restarts == restarts, generation
    assert emitters.idle == [0, 0]


def test_optimizing_instances_rank_by_fitness_and_restart_only_when_converged():
    config = mae(**{"body.segments": 1, "search.batch": 8, "search.fitness_emitters": 1})
    emitters = ThresholdEmitters(config, np.random.default_rng(0), 4)
    elites = np.zeros((3, 8))
    emitters.ask(elites)
    told: list[list[float]] = []
    for cma in emitters.instances:
        cma.tell = lambda pairs, tell=cma.tell: (told.append([loss for _, loss in pairs]),
                                                 tell(pairs))[1]
    optimizing = emitters.instances[0]
    emitters.thresholds[:] = [0.0, 10.0, 50.0, 50.0]  # nothing beats cells 2 and 3
    # by fitness cell 2's 40 comes first; by improvement cell 0's 5 (the only one above 0)
    emitters.tell(np.array([0, 1, 2, -1, 0, 1, 2, 3]),
                  np.array([5.0, 8.0, 40.0, 99.0, 5.0, 8.0, 40.0, 6.0]), elites)
    assert told[0][:3] == [-5.0, -8.0, -40.0] and told[0][3] > 1e9  # broken: last
    assert told[1] == [-5.0, 2.0, 10.0, 44.0]  # minus the improvement f - t_e
    assert emitters.restarts == 0 and emitters.instances[0] is optimizing
    emitters.thresholds[:] = 99.0  # now no genome improves any cell
    for _ in range(3):
        emitters.ask(elites)
        emitters.tell(np.zeros(8, dtype=np.int64), np.zeros(8), elites)
    assert emitters.instances[0] is optimizing and emitters.restarts == 3  # the other one


@pytest.mark.parametrize("engine", ("pymunk", "box2d"))
def test_the_map_is_the_same_on_1_and_2_workers(tmp_path, engine):
    same_map_on_1_and_2_workers(mae(**{"body.engine": engine, "ga.generations": 4}), tmp_path)


@pytest.mark.parametrize("engine", ("pymunk", "box2d"))
def test_resume_after_sigkill_equals_an_uninterrupted_run(tmp_path, engine):
    if engine == "box2d":
        pytest.importorskip("Box2D")
    config = tmp_path / "short.yaml"
    config.write_text("fitness: {seconds: 3.0}\n")
    resume_equals_uninterrupted(tmp_path, [
        "evolve", "--algorithm", "map-elites", "--emitter", "cma-mae", "--emitters", "2",
        "--learning-rate", "0.2", "--patience", "2", "--config", config, "--engine", engine, "--segments", "2",
        "--cells", "6,5", "--initial", "16", "--batch", "8", "--generations", "8",
        "--seed", "5", "--workers", "2",
        # one engine with an optimizing instance, the other without
        "--fitness-emitters", "1" if engine == "pymunk" else "0"])


@pytest.mark.parametrize("engine", ("pymunk", "box2d"))
def test_a_signal_stops_it_cleanly(tmp_path, engine):
    if engine == "box2d":
        pytest.importorskip("Box2D")
    out = tmp_path / "run"
    proc, err = start_in_session(
        tmp_path, "evolve", "--algorithm", "map-elites", "--emitter", "cma-mae", "--engine",
        engine, *SMALL, "--initial", "8", "--batch", "8", "--emitters", "2",
        "--generations", "500", "--out", str(out))
    wait_until(lambda: out.exists() and rows(out) >= 3, 120, what="three generations")
    last = stop_and_check(proc, err, signal.SIGTERM)
    assert f"creepture-lab evolve --resume {out}" in last


def test_a_run_switches_to_cma_mae_and_back_mid_run(tmp_path):
    with cl.Evolution(small(**{"ga.generations": 6}), cl.LocalEvaluator(),
                      tmp_path / "run") as run:
        run.step()
        run.set_config(run.config.with_overrides({"search.emitter": "cma-mae",
                                                  "search.emitters": 2}), "cli")
        run.step()
        assert run.search.mae is not None and len(run.search.mae.instances) == 2
        moved = run.search.mae.thresholds > run.config.search.qd_offset
        assert moved.any()  # the cells the instances' genomes beat
        run.set_config(run.config.with_value("search.emitter", "crossover"), "cli")
        run.step()
        assert run.search.mae is None and run.generation == 3


@pytest.mark.parametrize("args, fragment", [
    (["--emitters", "0"], "search.emitters must be in [1, 1000]"),
    (["--learning-rate", "0"], "search.learning_rate must be in (0, 1]"),
    (["--patience", "0"], "search.patience must be in [1, 100000]"),
    (["--emitters", "40"], "search.batch must be at least 4 x search.emitters"),
    (["--emitters", "2", "--fitness-emitters", "3"], "at most search.emitters (2); got 3"),
    (["--fitness-emitters", "-1"], "search.fitness_emitters must be in [0, 1000]"),
])
def test_bad_settings_get_one_line(capsys, tmp_path, args, fragment):
    line = one_line_error(capsys, "evolve", "--algorithm", "map-elites", "--emitter",
                          "cma-mae", "--batch", "70", *args, "--out", tmp_path / "x")
    assert fragment in line and not (tmp_path / "x").exists()
    with pytest.raises(ConfigError, match="at least 4 x"):
        mae(**{"search.batch": 7})
    with pytest.raises(ConfigError, match="at most search.emitters"):
        small(**{"search.emitters": 1, "search.fitness_emitters": 2})
