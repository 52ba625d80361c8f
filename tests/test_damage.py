"""Damage to the body (body.damage): a dead motor applies no torque, a stuck joint does not
move, a lost segment's joints go limp; the spec is validated in one place."""

from __future__ import annotations

import json
import math
import re
import subprocess
import sys

import numpy as np
import pytest
from conftest import ROOT

from creepture_lab import ConfigError, LabConfig, load_genome, simulate
from creepture_lab.model.damage import joint_settings, normalise
from creepture_lab.model.physics import build
from creepture_lab.model.physics.layout import Layout

GAIT = ROOT / "tests" / "data" / "gait-2-segments.yaml"
ENGINES = ["pymunk", pytest.param("box2d", marks=pytest.mark.skipif(
    __import__("importlib").util.find_spec("Box2D") is None, reason="box2d not installed"))]


def damaged(spec: str, engine: str | None = None) -> LabConfig:
    """The gait's own config (its engine, unless given) with this damage."""
    config = load_genome(GAIT).config.with_value("body.damage", spec)
    return config if engine is None else config.with_value("body.engine", engine)


def joint_angles(frames: np.ndarray, layout: Layout) -> np.ndarray:
    """(ticks, joints) in degrees: each circle's angle less its beam's."""
    circles = [h.circle for h in layout.hinges]
    beams = [h.beam for h in layout.hinges]
    return np.degrees(frames[:, circles, 2] - frames[:, beams, 2])


def test_specs_are_read_normalised_and_checked():
    assert normalise(" dead:3 , stuck:2@-30.5,lost:1,") == "dead:3,stuck:2@-30.5,lost:1"
    assert normalise(["dead:1", "stuck:4"]) == "dead:1,stuck:4"
    assert normalise("") == ""
    config = LabConfig.from_dict({"body": {"segments": 2, "damage": ["dead:4", "lost:1"]}})
    assert config.body.damage == "dead:4,lost:1"
    for spec, says in (("dead:5", "no joint 5 on a 2-segment body (joints 1 to 4)"),
                       ("lost:0", "no segment 0"),
                       ("stuck:1@95", "within the joint limit (+-90 degrees)"),
                       ("dead:1@30", "cannot read 'dead:1@30'"),
                       ("limp:1", "cannot read 'limp:1'")):
        with pytest.raises(ConfigError, match=re.escape(says)):
            LabConfig.from_dict({"body": {"segments": 2, "damage": spec}})
    with pytest.raises(ConfigError, match="must be a string"):
        LabConfig.from_dict({"body": {"damage": 3}})


def test_joint_settings_follow_the_spec():
    torque, limit = 500.0, math.radians(90)
    plain = joint_settings("", 2, torque, 90.0)
    assert [(j.torque, j.lower, j.upper) for j in plain] == [(torque, -limit, limit)] * 4
    hurt = joint_settings("dead:1,stuck:2@30,lost:2", 2, torque, 90.0)
    assert [j.torque for j in hurt] == [0.0, 0.0, 0.0, 0.0]
    assert hurt[1].lower == hurt[1].upper == math.radians(30)
    assert (hurt[0].lower, hurt[2].lower, hurt[3].upper) == (-limit, -limit, limit)


@pytest.mark.parametrize("engine", ENGINES)
def test_a_dead_motor_applies_no_torque(engine):
    config = damaged("dead:1", engine)
    creatures = build(config, 1)
    rates = np.full((1, config.num), 5.0)
    impulses = []
    for _ in range(120):
        creatures.set_rates(rates)
        creatures.step()
        impulses.append(creatures.motor_impulses()[0].copy())
    impulses = np.abs(np.array(impulses))
    assert impulses[:, 0].max() == 0.0          # the dead motor
    assert impulses[:, 1:].max(axis=0).min() > 0  # every other motor pushes


@pytest.mark.parametrize("engine", ENGINES)
def test_a_stuck_joint_does_not_move(engine):
    saved = load_genome(GAIT)
    config = damaged("stuck:2@30,stuck:3", engine)
    result = simulate([saved.genome], config, record=True)[0]
    angles = joint_angles(result.frames, Layout.of(config.body))
    # after the first second, in which the seized joint turns to 30: it gives no more than
    # the solver's few degrees under the body's knocks, where a free one swings 30 and more
    settled = angles[60:]
    assert np.abs(settled[:, 1] - 30.0).max() < 5.0
    assert np.abs(settled[:, 2]).max() < 5.0
    assert np.ptp(settled[:, 0]) > 30 and np.ptp(settled[:, 3]) > 30  # the others swing
    free = simulate([saved.genome], damaged("", engine), record=True)[0]
    assert np.ptp(joint_angles(free.frames, Layout.of(config.body))[60:, 1]) > 30


def test_losing_every_motor_stops_the_creature_and_damage_costs_distance():
    saved = load_genome(GAIT)
    whole = simulate([saved.genome], damaged(""))[0]
    assert whole.fitness == simulate([saved.genome], saved.config)[0].fitness  # "" = undamaged
    limp = simulate([saved.genome], damaged("lost:1,lost:2"))[0]
    assert abs(limp.distance) < 2.0 < whole.distance
    one = simulate([saved.genome], damaged("dead:1"))[0]
    assert one.distance < whole.distance


def test_replay_damage_from_the_command_line():
    def replay(*args):
        return subprocess.run([sys.executable, "-m", "creepture_lab", "replay", str(GAIT),
                               "--seconds", "20", "--json", *args],
                              capture_output=True, text=True, cwd=ROOT, timeout=120)

    whole, limp = replay(), replay("--damage", "lost:1,lost:2")
    assert whole.returncode == limp.returncode == 0, limp.stderr
    assert abs(json.loads(limp.stdout)["distance"]["20"]) < 2.0 < \
        json.loads(whole.stdout)["distance"]["20"]
    bad = replay("--damage", "dead:9")
    assert bad.returncode == 2 and bad.stderr.strip().splitlines() == [
        "error: body.damage: dead:9: no joint 9 on a 2-segment body (joints 1 to 4)"]
