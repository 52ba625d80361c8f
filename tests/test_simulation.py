import math

import numpy as np
import pytest

from creepture_lab import simulation
from creepture_lab.body import build_creature
from creepture_lab.config import LabConfig
from creepture_lab.evaluation import LocalEvaluator, ProcessEvaluator
from creepture_lab.errors import GenomeError
from creepture_lab.genome import Genome
from creepture_lab.motors import MotorRates
from creepture_lab.simulation import simulate

CFG4 = LabConfig()
CFG2 = LabConfig().with_value("body.segments", 2)


def genomes(n, segments=4, seed=0):
    rng = np.random.default_rng(seed)
    return [Genome.random(segments, rng) for _ in range(n)]


def test_body_geometry_matches_model_md():
    c = build_creature(CFG4.body)
    assert len(c.beams) == 4 and len(c.circles) == 5 and len(c.motors) == 8
    xs = [b.position.x for b in c.beams]
    assert np.allclose(np.diff(xs), 9.5) and xs[0] == 0
    assert c.circles[0].position.x == pytest.approx(-2.75)
    assert c.head.position.x == pytest.approx(3 * 9.5 + 2.75)
    assert all(b.position.y == 2.0 for b in c.bodies)
    assert c.beams[0].mass == pytest.approx(8.0)               # 4 x 2 box, density 1
    assert c.circles[1].mass == pytest.approx(2 * math.pi * 4)  # two fused circles


def test_motor_sign_positive_output_turns_circle_counter_clockwise():
    cfg = LabConfig().with_overrides({"body.segments": 1, "body.gravity": 0.0})
    c = build_creature(cfg.body)
    c.motors[1].rate = 1.0
    for _ in range(30):
        c.space.step(cfg.body.step)
    head, beam = c.circles[1], c.beams[0]
    assert head.angular_velocity - beam.angular_velocity == pytest.approx(1.0, abs=1e-6)


def test_vectorised_motor_rates_reach_chipmunk():
    creatures = [build_creature(CFG2.body) for _ in range(3)]
    motors = [m for c in creatures for m in c.motors]
    rates = MotorRates(motors)
    assert rates.vectorised
    values = np.arange(len(motors), dtype=float) * 1.5 - 4
    rates.set(values)
    assert [m.rate for m in motors] == values.tolist()


def test_still_creature_stays_put():
    cfg = CFG4.with_overrides({"cpg.m1": 0.0, "cpg.m2": 0.0})
    r = simulate(genomes(1), cfg, times=(20.0,))[0]
    assert r.valid and abs(r.distance) < 0.05 and r.distances[20.0] == r.distance


def test_random_genomes_mostly_go_nowhere():
    rs = simulate(genomes(40, seed=9), CFG4)
    fit = np.array([r.fitness for r in rs])
    assert all(r.valid for r in rs)
    assert -15 < np.median(fit) < 0
    assert np.mean([r.distance > 0 for r in rs]) < 0.5


def test_result_does_not_depend_on_batch_position_or_process():
    pool = genomes(50, seed=1)
    target = pool[17]
    alone = simulate([target], CFG4)[0].fitness
    in_batch = [r.fitness for r in simulate(pool, CFG4)]
    assert in_batch[17] == alone
    moved = pool[:17] + pool[18:]
    for at in (0, 31, 49):
        batch = moved[:at] + [target] + moved[at:]
        assert simulate(batch, CFG4)[at].fitness == alone
    with ProcessEvaluator(2) as ev:
        through_pool = [r.fitness for r in ev.evaluate(pool, CFG4)]
    assert through_pool == in_batch
    assert [r.fitness for r in LocalEvaluator().evaluate(pool, CFG4)] == in_batch


def test_built_late_in_a_busy_process_gives_the_same_result():
    g = genomes(1, segments=2, seed=5)
    first = simulate(g, CFG2)[0].fitness
    junk = [build_creature(CFG4.body) for _ in range(30)]  # moves pymunk's global id counter
    assert simulate(g, CFG2)[0].fitness == first
    del junk


def test_longer_simulation_does_not_change_the_fitness_window():
    g = genomes(3, segments=2, seed=2)
    short = simulate(g, CFG2)
    long = simulate(g, CFG2, times=(20.0, 40.0, 60.0), record=True)
    for a, b in zip(short, long):
        assert a.fitness == b.fitness and a.distances == {} and b.distances[20.0] == a.distance
        assert b.frames.shape == (3601, 5, 3) and b.outputs.shape == (3600, 4)


def test_energy_measures_and_distance_measures():
    g = genomes(2, seed=4)
    drive = simulate(g, CFG4)
    mech = simulate(g, CFG4.with_value("fitness.energy", "mechanical"))
    com = simulate(g, CFG4.with_value("fitness.distance", "com"))
    for d, m, c in zip(drive, mech, com):
        assert d.distance == m.distance and d.energy > 0 and m.energy > 0
        assert d.energy != m.energy
        assert abs(c.distance - d.distance) < 20  # the head and the body move together
        assert d.fitness == pytest.approx(d.distance - 0.01 * d.energy / 8)


def test_blown_up_physics_is_flagged_never_a_winner(monkeypatch):
    real = simulation.build_creature

    def sabotaged(body):
        c = real(body)
        c.beams[0].velocity = (5e4, 0.0)  # absurd speed from the start
        return c

    monkeypatch.setattr(simulation, "build_creature", sabotaged)
    r = simulate(genomes(2), CFG4)
    assert [x.valid for x in r] == [False, False]
    assert r[0].fitness == -math.inf and r[0].reason


def test_sinking_is_flagged(monkeypatch):
    real = simulation.build_creature

    def sunk(body):
        c = real(body)
        for b in c.bodies:  # the whole creature below the ground slab
            b.position = (b.position.x, b.position.y - 20.0)
        return c

    monkeypatch.setattr(simulation, "build_creature", sunk)
    r = simulate(genomes(1), CFG4)[0]
    assert not r.valid and r.fitness == -math.inf


def test_genome_must_fit_the_config():
    with pytest.raises(GenomeError, match="2 segments but the config has 4"):
        simulate(genomes(1, segments=2), CFG4)


def test_worst_window_fitness():
    from creepture_lab.fitness import worst_window_fitness

    # parts gain 10, 10, 2 distance with no energy: 3 x the worst part
    assert worst_window_fitness([10.0, 20.0, 22.0], [0.0, 0.0, 0.0], 0.01, 4) == 6.0
    assert worst_window_fitness([10.0], [400.0], 0.01, 4) == 10.0 - 0.01 * 400 / 4


def test_one_window_is_the_paper_and_windows_reward_keeping_going():
    g = genomes(6, segments=2, seed=8)
    base = CFG2.with_value("fitness.seconds", 30.0)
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
    plain = [r.fitness for r in simulate(g, CFG4)]
    zero = simulate(g, CFG4.with_overrides({"cpg.feedback": "contact", "cpg.feedback_gain": 0.0}))
    fed = simulate(g, CFG4.with_overrides({"cpg.feedback": "contact", "cpg.feedback_gain": 1.0}))
    assert [r.fitness for r in zero] == plain
    assert [r.fitness for r in fed] != plain and all(r.valid for r in fed)


def test_contacts_seen_at_rest():
    c = build_creature(CFG4.body)
    probe = simulation._Probe(c, "head")
    assert probe.contacts(CFG4.body.radius) == [1.0] * 8
    for b in c.bodies:
        b.position = (b.position.x, b.position.y + 5.0)
    assert probe.contacts(CFG4.body.radius) == [0.0] * 8
