"""The servo drive (``body.drive: servo``): a joint holds the angle its CPG's output names."""

import numpy as np
import pytest

from creepture_lab.errors import ConfigError
from creepture_lab.model.config import LabConfig
from creepture_lab.model.genome import Genome
from creepture_lab.model.simulation import servo_rates, simulate

pytest.importorskip("Box2D", reason="the box2d engine needs the [box2d] extra")


def steady_config(engine: str, drive: str) -> LabConfig:
    """A 1-segment creature whose CPGs settle to a constant Output: no adaptation (beta = 0)
    and no extensor gain (m1 = 0), so each CPG's output goes to m2 ue / (1 + w0) = 50."""
    cfg = LabConfig()
    for key, value in (("body.engine", engine), ("body.segments", 1), ("body.drive", drive),
                       ("cpg.beta", 0.0), ("cpg.m1", 0.0), ("cpg.m2", 150.0),
                       ("fitness.seconds", 10.0)):
        cfg = cfg.with_value(key, value)
    return cfg


def still_genome() -> Genome:
    return Genome(np.zeros((2, 2), dtype=np.int8), np.full((2, 4), 0.2))


@pytest.mark.parametrize("engine", ("pymunk", "box2d"))
def test_a_servo_joint_settles_at_its_target_where_a_speed_joint_runs_to_its_stop(engine):
    limit = 90.0
    target = limit * np.tanh(50.0 / 150.0)  # 28.9 degrees
    ends = {}
    for drive in ("speed", "servo"):
        ev = simulate([still_genome()], steady_config(engine, drive), record=True)[0]
        assert ev.valid and ev.outputs is not None and ev.joint_angles is not None
        assert ev.outputs[-1] == pytest.approx([50.0, 50.0], rel=1e-3)
        ends[drive] = np.degrees(ev.joint_angles[-60:])  # the last second
    # both joints of the speed drive are pushed onto their +90 degree stop...
    assert np.all(ends["speed"] > limit - 3.0)
    # ...and the servo's hold the target against gravity, and keep still there
    assert np.abs(ends["servo"] - target).max() < 2.0
    assert np.ptp(ends["servo"], axis=0).max() < 0.5


def test_servo_rates_pull_back_towards_the_target():
    cfg = LabConfig().with_value("body.drive", "servo").body
    output = np.array([[0.0, 0.0, 1e6, -1e6]])
    angles = np.array([[0.1, -0.1, 0.0, 0.0]])
    rates = servo_rates(output, angles, cfg)
    half_pi = np.pi / 2
    assert rates == pytest.approx(10.0 * np.array([[-0.1, 0.1, half_pi, -half_pi]]))


@pytest.mark.parametrize("engine", ("pymunk", "box2d"))
def test_the_servo_drive_is_deterministic_and_batch_independent(engine):
    cfg = LabConfig()
    for key, value in (("body.engine", engine), ("body.segments", 2),
                       ("body.drive", "servo"), ("fitness.seconds", 5.0)):
        cfg = cfg.with_value(key, value)
    rng = np.random.default_rng(3)
    gs = [Genome.random(2, rng) for _ in range(3)]
    together = simulate(gs, cfg)
    alone = [simulate([g], cfg)[0] for g in gs]
    assert [e.fitness for e in together] == [e.fitness for e in alone]
    speed = simulate(gs, cfg.with_value("body.drive", "speed"))
    assert [e.distance for e in speed] != [e.distance for e in together]


def test_a_drive_outside_the_choices_is_refused_in_one_line():
    with pytest.raises(ConfigError, match="body.drive") as err:
        LabConfig().with_value("body.drive", "torque")
    assert "\n" not in str(err.value)
