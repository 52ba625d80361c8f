"""The simulation and both physics engines, held to the same expectations (model.md)."""

import math

import numpy as np
import pytest
from pymunk._chipmunk import lib

from creepture_lab.errors import GenomeError
from creepture_lab.model import physics, simulation
from creepture_lab.model.config import LabConfig
from creepture_lab.model.genome import Genome
from creepture_lab.model.physics import Layout
from creepture_lab.model.simulation import simulate
from creepture_lab.runs.evaluation import LocalEvaluator, ProcessEvaluator

pytest.importorskip("Box2D", reason="the box2d engine needs the [box2d] extra")
ENGINES = ("pymunk", "box2d")


def config(engine: str, segments: int = 4, **overrides) -> LabConfig:
    return LabConfig().with_overrides({"body.engine": engine, "body.segments": segments,
                                       **overrides})


def genomes(n, segments=4, seed=0):
    rng = np.random.default_rng(seed)
    return [Genome.random(segments, rng) for _ in range(n)]


def test_layout_is_the_original_body_as_built():
    lay = Layout.of(LabConfig().body)
    beams = [lay.bodies[i] for i in lay.beams]
    assert [b.x for b in beams] == [0, 11, 22, 33] and all(b.y == 2.0 for b in lay.bodies)
    right = [lay.bodies[h.circle].x for h in lay.hinges[1::2]]
    left = [lay.bodies[h.circle].x for h in lay.hinges[0::2]]
    assert right == [3, 14, 25, 36] and left == [-3, 7, 18, 29]  # truncated toward zero
    assert lay.hinges[1].beam_anchor == (1.75, 0.0) and lay.hinges[1].circle_anchor == (-1.0, 0.0)
    assert lay.hinges[0].beam_anchor == (-1.75, 0.0) and lay.hinges[0].circle_anchor == (1.0, 0.0)
    assert [w.anchor for w in lay.welds] == [(5.0, 2.0), (16.0, 2.0), (27.0, 2.0)]  # midpoints
    assert lay.head == lay.hinges[-1].circle and lay.bodies[lay.head].x == 36
    assert lay.masses[0] == 8.0 and lay.masses[1] == pytest.approx(4 * math.pi)
    # Box2D's island order: from the newest body, each body's joints newest first.
    assert Layout.of(config("pymunk", 2).body).box2d_solve_order() == \
        [("weld", 0), ("hinge", 2), ("hinge", 3), ("hinge", 1), ("hinge", 0)]
    assert config("pymunk", 1, **{"body.first_beam_friction": 0.2}).body.first_beam_friction \
        == 0.2


@pytest.mark.parametrize("engine", ENGINES)
def test_engine_builds_the_layout_at_rest(engine):
    cfg = config(engine, 3)
    world = physics.build(cfg, 2)
    state = world.state()
    lay = world.layout
    assert state.shape == (2, 9, 6)
    assert np.allclose(state[0, :, 0], [p.x for p in lay.bodies])
    assert np.allclose(state[..., 1], 2.0) and not state[..., 3:].any()


@pytest.mark.parametrize("engine", ENGINES)
def test_motor_sign_positive_output_turns_circle_counter_clockwise(engine):
    cfg = config(engine, 1, **{"world.gravity": 0.0})
    world = physics.build(cfg, 1)
    for _ in range(60):
        world.set_rates(np.array([[0.0, 1.0]]))  # joint 1: the right hinge
        world.step()
    s = world.state()[0]
    right = world.layout.hinges[1]
    assert s[right.circle, physics.SPIN] - s[right.beam, physics.SPIN] == \
        pytest.approx(1.0, abs=1e-4)


@pytest.mark.parametrize("engine", ENGINES)
def test_batched_struct_views_agree_with_the_bindings(engine):
    world = physics.build(config(engine, 2), 3)
    rates = np.arange(12, dtype=float).reshape(3, 4) * 1.5 - 4
    world.set_rates(rates)
    if engine == "pymunk":
        assert world._rates is not None and world._poses is not None  # vectorised
        got = [lib.cpSimpleMotorGetRate(m) for c in world._creatures for m in c.motors]
        assert got == rates.ravel().tolist()
        slow = world._read_slow().reshape(3, 6, 6)
    else:
        assert world._speeds is not None and world._poses is not None
        got = [j.motorSpeed for j in world._hinges]
        assert got == rates.astype(np.float32).ravel().tolist()
        slow = np.array([(b.position.x, b.position.y, b.angle, b.linearVelocity.x,
                          b.linearVelocity.y, b.angularVelocity)
                         for b in world._bodies]).reshape(3, 6, 6)
    for _ in range(20):
        world.step()
    if engine == "pymunk":
        slow = world._read_slow().reshape(3, 6, 6)
    else:
        slow = np.array([(b.position.x, b.position.y, b.angle, b.linearVelocity.x,
                          b.linearVelocity.y, b.angularVelocity)
                         for b in world._bodies]).reshape(3, 6, 6)
    assert np.array_equal(world.state(), slow)


@pytest.mark.parametrize("engine", ENGINES)
def test_still_creature_settles_then_stays_put(engine):
    # With the motors at rest, the starting gaps close in the first half second (the head
    # moves back by about 2, as in the original); after that nothing moves.
    cfg = config(engine, **{"cpg.m1": 0.0, "cpg.m2": 0.0})
    r = simulate(genomes(1), cfg, times=(1.0, 5.0, 20.0))[0]
    assert r.valid and -2.1 < r.distances[1.0] < -1.9 and r.distances[20.0] == r.distance
    assert abs(r.distances[20.0] - r.distances[1.0]) < 0.01


def test_pymunk_closes_the_starting_gaps_as_box2d_does():
    still = {"cpg.m1": 0.0, "cpg.m2": 0.0}
    for segments in (2, 3, 5):
        a, b = (simulate(genomes(1, segments), config(engine, segments, **still),
                         times=(0.25, 1.0))[0] for engine in ENGINES)
        for t in (0.25, 1.0):
            assert abs(a.distances[t] - b.distances[t]) < 0.01, (segments, t)


@pytest.mark.parametrize("engine", ENGINES)
def test_random_genomes_mostly_go_nowhere(engine):
    rs = simulate(genomes(40, seed=9), config(engine))
    fit = np.array([r.fitness for r in rs])
    assert all(r.valid for r in rs)
    assert -15 < np.median(fit) < 0
    assert np.mean([r.distance > 0 for r in rs]) < 0.5


@pytest.mark.parametrize("engine", ENGINES)
def test_result_does_not_depend_on_batch_position_or_process(engine):
    cfg = config(engine)
    pool = genomes(50, seed=1)
    target = pool[17]
    alone = simulate([target], cfg)[0].fitness
    in_batch = [r.fitness for r in simulate(pool, cfg)]
    assert in_batch[17] == alone
    moved = pool[:17] + pool[18:]
    for at in (0, 31, 49):
        batch = moved[:at] + [target] + moved[at:]
        assert simulate(batch, cfg)[at].fitness == alone
    with ProcessEvaluator(2) as ev:
        through_pool = [r.fitness for r in ev.evaluate(pool, cfg)]
    assert through_pool == in_batch
    assert [r.fitness for r in LocalEvaluator().evaluate(pool, cfg)] == in_batch


@pytest.mark.parametrize("engine", ENGINES)
def test_built_late_in_a_busy_process_gives_the_same_result(engine):
    cfg = config(engine, 2)
    g = genomes(1, segments=2, seed=5)
    first = simulate(g, cfg)[0].fitness
    junk = physics.build(config(engine), 30)  # moves the engine's global counters
    assert simulate(g, cfg)[0].fitness == first
    del junk


@pytest.mark.parametrize("engine", ENGINES)
def test_longer_simulation_does_not_change_the_fitness_window(engine):
    cfg = config(engine, 2)
    g = genomes(3, segments=2, seed=2)
    short = simulate(g, cfg)
    long = simulate(g, cfg, times=(20.0, 40.0, 60.0), record=True)
    for a, b in zip(short, long):
        assert a.fitness == b.fitness and a.distances == {} and b.distances[20.0] == a.distance
        assert b.frames.shape == (3601, 6, 3) and b.outputs.shape == (3600, 4)
        assert b.contacts.shape == (3601, 4) and b.joint_angles.shape == (3601, 4)
        assert b.contacts[0].all()  # every circle starts on the ground
        assert np.abs(b.joint_angles).max() < math.pi / 2 + 0.3  # the +-90 degree limits (soft)


@pytest.mark.parametrize("engine", ENGINES)
def test_energy_measures_and_distance_measures(engine):
    cfg = config(engine)
    g = genomes(2, seed=4)
    drive = simulate(g, cfg)
    mech = simulate(g, cfg.with_value("fitness.energy", "mechanical"))
    com = simulate(g, cfg.with_value("fitness.distance", "com"))
    for d, m, c in zip(drive, mech, com):
        assert d.distance == m.distance and d.energy > 0 and m.energy > 0
        assert d.energy != m.energy
        assert abs(c.distance - d.distance) < 20  # the head and the body move together
        assert d.fitness == pytest.approx(d.distance - 0.01 * d.energy / 8)


def test_both_engines_run_the_same_cpg_and_the_same_drive_energy():
    g = genomes(3, seed=12)
    a = simulate(g, config("pymunk"), record=True)
    b = simulate(g, config("box2d"), record=True)
    for x, y in zip(a, b):
        assert np.array_equal(x.outputs, y.outputs) and x.energy == y.energy
        assert x.distance != y.distance  # two different engines


class _Poisoned:
    """An engine whose first creature reports ``bad`` values after ``after`` steps."""

    def __init__(self, world, after, bad):
        self.world, self.after, self.bad, self.steps = world, after, bad, 0
        self.layout, self.count = world.layout, world.count

    def set_rates(self, rates):
        self.world.set_rates(rates)

    def step(self):
        self.world.step()
        self.steps += 1

    def state(self):
        s = self.world.state()
        if self.steps > self.after:
            s[0, :, self.bad[0]] = self.bad[1]
        return s

    def motor_impulses(self):
        return self.world.motor_impulses()

    def retire(self, creature):
        self.world.retire(creature)


@pytest.mark.parametrize("bad, reason", [((physics.VX, 5e4), "absurd speed"),
                                         ((physics.Y, -18.0), "sank through the ground"),
                                         ((physics.X, math.nan), "non-finite state")])
def test_blown_up_physics_is_flagged_never_a_winner(monkeypatch, bad, reason):
    real = physics.build
    monkeypatch.setattr(simulation.physics, "build",
                        lambda cfg, n: _Poisoned(real(cfg, n), 100, bad))
    r = simulate(genomes(2), LabConfig())
    assert not r[0].valid and r[0].fitness == -math.inf and r[0].reason == reason
    assert r[1].valid and math.isfinite(r[1].fitness)


def test_genome_must_fit_the_config():
    with pytest.raises(GenomeError, match="2 segments but the config has 4"):
        simulate(genomes(1, segments=2), LabConfig())


def test_worst_window_fitness():
    from creepture_lab.model.fitness import worst_window_fitness

    # parts gain 10, 10, 2 distance with no energy: 3 x the worst part
    assert worst_window_fitness([10.0, 20.0, 22.0], [0.0, 0.0, 0.0], 0.01, 4) == 6.0
    assert worst_window_fitness([10.0], [400.0], 0.01, 4) == 10.0 - 0.01 * 400 / 4


def test_one_window_is_the_paper_and_windows_reward_keeping_going():
    g = genomes(6, segments=2, seed=8)
    base = config("pymunk", 2, **{"fitness.seconds": 30.0})
    plain = simulate(g, base)
    one = simulate(g, base.with_value("fitness.windows", 1))
    three = simulate(g, base.with_value("fitness.windows", 3), times=(10.0, 20.0, 30.0))
    assert [r.fitness for r in plain] == [r.fitness for r in one]
    for r in three:
        d = [r.distances[t] for t in (10.0, 20.0, 30.0)]
        steps = [d[0], d[1] - d[0], d[2] - d[1]]
        assert r.fitness <= 3 * min(steps) + 1e-9  # energy only lowers it
        assert r.distance == d[2]


def test_contact_feedback_off_by_default_and_with_zero_gain():
    g = genomes(4, seed=6)
    cfg = LabConfig()
    plain = [r.fitness for r in simulate(g, cfg)]
    zero = simulate(g, cfg.with_overrides({"cpg.feedback": "contact", "cpg.feedback_gain": 0.0}))
    fed = simulate(g, cfg.with_overrides({"cpg.feedback": "contact", "cpg.feedback_gain": 1.0}))
    assert [r.fitness for r in zero] == plain
    assert [r.fitness for r in fed] != plain and all(r.valid for r in fed)
