"""The lab's engine without a browser: commands, proposals, resets, resume."""

import time

import pytest
from conftest import wait_until

from creepture_lab.errors import ConfigError
from creepture_lab.model.config import LabConfig
from creepture_lab.runs.evaluation import LocalEvaluator
from creepture_lab.runs.runner import LabRunner

SMALL = LabConfig().with_overrides({"body.segments": 1, "ga.population": 6, "ga.elites": 2,
                                    "ga.generations": 50, "fitness.seconds": 2.0})




@pytest.fixture
def engine(tmp_path):
    e = LabRunner(SMALL, LocalEvaluator(), tmp_path)
    events = []
    e.subscribe(lambda name, payload: events.append(name))
    e.events = events
    e.start_thread()
    yield e
    e.shutdown()


def test_step_runs_exactly_one_generation(engine):
    engine.step()
    wait_until(lambda: engine.status.generation == 1 and engine.status.state == "paused")
    time.sleep(0.3)
    assert engine.status.generation == 1
    assert "generation" in engine.events and "best" in engine.events


def test_start_pause_resume(engine):
    engine.start()
    wait_until(lambda: engine.status.generation >= 3)
    engine.pause()
    wait_until(lambda: engine.status.state == "paused")
    g = engine.status.generation
    time.sleep(0.5)
    assert engine.status.generation == g
    engine.resume()
    wait_until(lambda: engine.status.generation > g)


def test_proposals_apply_next_generation_and_bad_ones_are_refused(engine, tmp_path):
    engine.step()
    wait_until(lambda: engine.status.generation == 1)
    engine.propose("cpg.beta", 4.0)
    with pytest.raises(ConfigError, match="ga.elites"):
        engine.propose("ga.elites", 6)
    engine.step()
    wait_until(lambda: engine.status.generation == 2)
    assert engine.evolution.config.cpg.beta == 4.0
    assert "beta: 4.0" in (tmp_path / "run-001" / "config.yaml").read_text()
    assert engine.evolution.search.generation == 2


def test_segments_wait_for_reset_in_a_new_run_directory(engine, tmp_path):
    engine.step()
    wait_until(lambda: engine.status.generation == 1)
    engine.propose("body.segments", 2)
    assert engine.status.pending == {"body.segments": 2}
    engine.step()
    wait_until(lambda: engine.status.generation == 2)
    assert engine.evolution.config.body.segments == 1
    engine.reset()
    wait_until(lambda: engine.status.run.endswith("run-002"))
    assert engine.evolution.config.body.segments == 2 and engine.status.generation == 0
    assert (tmp_path / "run-001" / "best.yaml").exists()  # the first run is kept


def test_settings_that_wait_for_reset_are_checked_together_and_reset_always_takes_them(
        engine, tmp_path):
    engine.propose("fitness.min_seconds", 1.0)
    engine.propose("search.algorithm", "map-elites")
    with pytest.raises(ConfigError, match="search.algorithm map-elites needs fitness.window "
                                          ".*waiting for Reset"):
        engine.propose("fitness.window", "random")  # in force now, but Reset could not take it
    assert engine.config.fitness.window == "fixed"
    engine.propose("search.algorithm", "ga")  # the value in force: nothing waits for it
    assert engine.status.pending == {}
    engine.propose("genome.encoding", "wave")
    engine.propose("genome.switch_after", 2)  # needs the wave genes waiting with it
    assert engine.status.pending == {"genome.encoding": "wave", "genome.switch_after": 2}
    with pytest.raises(ConfigError, match="needs genome.encoding wave"):
        engine.propose("genome.encoding", "direct")  # would leave Reset a config it refuses
    with pytest.raises(ConfigError, match="needs genome.encoding wave"):
        engine.propose("search.algorithm", "random")
    assert engine.pending_config().genome.switch_after == 2
    engine.reset()
    wait_until(lambda: engine.status.run.endswith("run-002"))
    assert engine.evolution.config.genome.switch_after == 2
    assert "switch_after: 2" in (tmp_path / "run-002" / "config.yaml").read_text()


def test_a_restarted_lab_continues_the_newest_run(tmp_path):
    first = LabRunner(SMALL, LocalEvaluator(), tmp_path)
    first.start_thread()
    for _ in range(3):
        first.step()
    wait_until(lambda: first.status.generation == 3)
    first.shutdown()
    again = LabRunner(SMALL, LocalEvaluator(), tmp_path)
    assert again.resumed and again.evolution.generation == 3
    other = LabRunner(SMALL.with_value("cpg.beta", 3.0), LocalEvaluator(), tmp_path)
    assert not other.resumed and other.evolution.out.name == "run-002"


def test_a_finished_run_says_step_cannot_act_and_extends_by_n(tmp_path):
    engine = LabRunner(SMALL.with_value("ga.generations", 2), LocalEvaluator(), tmp_path)
    errors = []
    engine.subscribe(lambda name, payload: errors.append(payload) if name == "error" else None)
    engine.start_thread()
    try:
        engine.start()
        wait_until(lambda: engine.status.state == "finished", 60, what="the run's end")
        engine.step()  # nothing to step: says so
        wait_until(lambda: errors, 10, what="the refusal")
        assert errors == ["the run is finished at generation 2: extend it to go on"]
        engine.extend(3)
        wait_until(lambda: engine.status.state == "finished" and
                   engine.status.generation == 5, 60, what="three more generations")
        change = engine.snapshot().changes[-1]
        assert (change.key, change.old, change.new, change.generation) == \
            ("ga.generations", 2, 5, 3)
        assert change.stretch == 1  # the run's length: the same settings go on
        with pytest.raises(ConfigError, match="whole number of generations"):
            engine.extend(0)
    finally:
        engine.shutdown()
