"""Issue 10's pieces: terrains in both engines, feedback forms, the random fitness window."""

import csv
import re
from pathlib import Path

import numpy as np
import pytest
from conftest import run_cli

from creepture_lab.errors import ConfigError
from creepture_lab.model.config import LabConfig
from creepture_lab.model.cpg import CPGBatch
from creepture_lab.model.feedback import Feedback
from creepture_lab.model.genome import Genome, SavedGenome
from creepture_lab.model.physics import Layout, Terrain
from creepture_lab.model.simulation import simulate
from creepture_lab.search.ga import GeneticAlgorithm

pytest.importorskip("Box2D", reason="the box2d engine needs the [box2d] extra")
TERRAINS = ("flat", "slope", "steps", "rough")
DT = 1 / 60
DATA = Path(__file__).parent / "data"


def genomes(n, segments=3, seed=0):
    rng = np.random.default_rng(seed)
    return [Genome.random(segments, rng) for _ in range(n)]


@pytest.mark.parametrize("terrain", TERRAINS)
def test_terrain_shape_and_the_flat_starting_pad(terrain):
    cfg = LabConfig().with_value("world.terrain", terrain)
    lay = Layout.of(cfg.body)
    t = Terrain.of(cfg.world, lay)
    x = np.linspace(-5.0, 40.0, 50)  # under the creature at the start
    assert np.all(t.height(x) == 0.0)
    ahead = t.height(np.array([60.0, 120.0, 200.0]))
    if terrain == "flat":
        assert not ahead.any()
    elif terrain == "slope":  # 5 degrees uphill from the end of the pad
        assert ahead[1] - ahead[0] == pytest.approx(60 * np.tan(np.radians(5.0)))
    elif terrain == "steps":  # a 0.5 step every 10
        assert np.all(np.diff(ahead) > 0) and ahead[1] - ahead[0] == pytest.approx(3.0)
    else:  # bumps up to the amplitude, the same for the same seed, others for another
        h = t.height(np.linspace(-250, 1000, 5000))
        assert 0.9 < np.abs(h).max() <= 1.0 and np.std(h) > 0.2
        again = Terrain.of(cfg.world, lay)
        assert np.array_equal(again.ys, t.ys)
        other = Terrain.of(cfg.with_value("world.terrain_seed", 1).world, lay)
        assert not np.array_equal(other.ys, t.ys)
    # a point 2 above the surface is 2 away from it (up to the slope's cosine)
    x = np.array([[80.0, 130.0]])
    gap = t.clearance(x, t.height(x) + 2.0, 3.0)
    assert np.all((gap > 1.5) & (gap <= 2.0 + 1e-9))


@pytest.mark.parametrize("engine", ("pymunk", "box2d"))
@pytest.mark.parametrize("terrain", TERRAINS)
def test_each_terrain_builds_in_each_engine_and_is_deterministic(engine, terrain):
    cfg = LabConfig().with_overrides({"body.engine": engine, "body.segments": 3,
                                      "world.terrain": terrain})
    pool = genomes(6)
    first = simulate(pool, cfg, times=(10.0,), record=True)
    alone = simulate(pool[4:5], cfg, times=(10.0,))[0]
    assert all(r.valid for r in first)
    assert first[4].fitness == alone.fitness and first[4].distances == alone.distances
    again = simulate(pool, cfg, times=(10.0,))
    assert [r.fitness for r in again] == [r.fitness for r in first]
    # feet touch the ground at the start on every terrain (the flat pad)
    assert all(r.contacts[0].all() for r in first)


@pytest.mark.parametrize("engine", ("pymunk", "box2d"))
def test_an_evolved_gait_meets_the_terrain_ahead(engine):
    saved = SavedGenome.from_yaml((DATA / "gait-2-segments.yaml").read_text())
    cfg = saved.config.with_value("body.engine", engine)
    far = {t: simulate([saved.genome], cfg.with_value("world.terrain", t), times=(60.0,))[0]
           for t in TERRAINS}
    assert far["flat"].distances[60.0] > 50  # it crawls
    assert len({round(r.distances[60.0], 6) for r in far.values()}) == 4
    assert all(r.valid for r in far.values())


def _period(out: np.ndarray) -> float:
    rising = np.flatnonzero((out[:-1] < 0) & (out[1:] >= 0))
    if len(rising) < 5:
        return float("nan")
    t = (rising + out[rising] / (out[rising] - out[rising + 1])) * DT
    return float(np.diff(t)[2:].mean())


def _lone_network(form: str, gain: float) -> tuple[CPGBatch, Feedback | None]:
    """Two uncoupled CPGs (the first is the one watched) and their feedback, if any."""
    cfg = LabConfig().with_overrides({"cpg.feedback": form, "cpg.feedback_gain": gain})
    net = CPGBatch(np.zeros((1, 2, 2)), np.array([[[0.5, 0, -0.2, 0.1], [0.1, 0.2, 0.3, -0.4]]]),
                   cfg.cpg, DT)
    feedback = Feedback(cfg.cpg, DT, np.zeros((1, 2, 2)), net.state) if form != "none" else None
    return net, feedback


def _lone_cpg(form: str, gain: float, contacts: float, angle: float) -> float:
    net, feedback = _lone_network(form, gain)
    c, a = np.full((1, 2), contacts), np.full((1, 2), angle)
    out = np.empty(60 * 40)
    for k in range(len(out)):
        signal = feedback(c, a) if feedback is not None else None
        out[k] = net.step(signal)[0][0, 0]
    return _period(out[600:])


@pytest.mark.parametrize("form", ("contact_events", "joint_angle"))
@pytest.mark.parametrize("gain", (0.5, 2.0, -2.0))
def test_new_feedback_forms_leave_a_resting_cpg_oscillating(form, gain):
    free = _lone_cpg("none", 0.0, 1.0, 0.0)
    assert 1.7 < free < 1.95
    # steady contact, and a joint held at a steady angle: the period stays within 10 %
    assert abs(_lone_cpg(form, gain, 1.0, 0.4) / free - 1) < 0.10


@pytest.mark.parametrize("gain", (0.5, 2.0, -2.0))
def test_joint_position_feedback_leaves_a_cpg_resting_in_the_starting_pose_oscillating(gain):
    free = _lone_cpg("none", 0.0, 1.0, 0.0)
    # steady contact, every joint at its starting angle 0: f = theta = 0
    assert abs(_lone_cpg("joint_position", gain, 1.0, 0.0) / free - 1) < 0.10
    # held slightly bent, k theta = 0.1: a small steady bias, the rhythm stays
    assert abs(_lone_cpg("joint_position", gain, 1.0, 0.1 / abs(gain)) / free - 1) < 0.10
    # held bent far enough, the bias stops it, as the contact level does
    assert np.isnan(_lone_cpg("joint_position", gain, 1.0, 1.0 / abs(gain)))


def test_joint_position_feedback_pulls_joints_off_their_limits():
    pool = genomes(12, segments=2, seed=3)
    cfg = LabConfig().with_overrides({"body.segments": 2, "fitness.seconds": 60.0})

    def at_limit(form: str, gain: float) -> float:
        runs = simulate(pool, cfg.with_overrides({"cpg.feedback": form,
                                                  "cpg.feedback_gain": gain}), record=True)
        angles = np.degrees(np.array([r.joint_angles for r in runs]))
        return float((np.abs(angles) > 85).mean())

    free = at_limit("none", 0.0)
    assert at_limit("joint_position", 2.0) < 0.8 * free  # a stretch reflex: restoring
    assert at_limit("joint_position", -2.0) > 1.5 * free  # the wrong sign pushes them out


@pytest.mark.parametrize("gain", (1.0, 0.5, -1.0))
def test_the_phase_reset_leaves_a_resting_cpg_oscillating(gain):
    free = _lone_cpg("none", 0.0, 1.0, 0.0)
    assert _lone_cpg("contact_reset", gain, 1.0, 0.0) == free  # steady contact: no touch-down
    assert _lone_cpg("contact_reset", gain, 0.0, 0.0) == free  # nor in the air


def _reset_cpg(gain: float, every: int, ticks: int = 60 * 40) -> np.ndarray:
    """A lone CPG whose foot touches down every ``every`` ticks (down for half of them)."""
    net, feedback = _lone_network("contact_reset", gain)
    assert feedback is not None
    out = np.empty(ticks)
    for k in range(ticks):
        down = float((k % every) >= every // 2)
        assert feedback(np.full((1, 2), down), None) is None  # a reset, not an input
        out[k] = net.step()[0][0, 0]
    return out


def test_the_phase_reset_entrains_a_cpg_to_its_touch_downs():
    free = _lone_cpg("none", 0.0, 1.0, 0.0)
    every = 90  # 1.5 s between touch-downs, against a free period of about 1.8 s
    assert abs(_period(_reset_cpg(1.0, every)[600:]) - every * DT) < 0.01
    assert abs(_period(_reset_cpg(0.5, every)[600:]) - every * DT) < 0.01
    assert _period(_reset_cpg(0.0, every)[600:]) == free  # k = 0: no reset at all
    # At a touch-down k = 1 sets the genome's start (Output = -m1 y1 = -700 * 0.5), k = -1 its
    # swap (the opposite phase: +m2 * 0.5)
    first = every // 2  # the tick of the first touch-down
    assert _reset_cpg(1.0, every, first + 1)[first] == -350.0
    assert _reset_cpg(-1.0, every, first + 1)[first] == 350.0


def test_the_phase_reset_takes_a_fraction_of_one_at_most():
    with pytest.raises(ConfigError, match=r"feedback_gain must be in \[-1, 1\] for contact_reset"):
        LabConfig().with_overrides({"cpg.feedback": "contact_reset", "cpg.feedback_gain": 1.5})


def test_the_contact_level_biases_a_resting_cpg_until_it_stops():
    assert np.isnan(_lone_cpg("contact", 1.0, 1.0, 0.0))  # no more oscillation


def test_feedback_forms_change_a_gait_and_zero_gain_changes_nothing():
    pool = genomes(3, segments=2, seed=4)
    cfg = LabConfig().with_value("body.segments", 2)
    plain = [r.fitness for r in simulate(pool, cfg)]
    for form in ("contact_events", "joint_angle", "joint_position", "contact_reset"):
        zero = simulate(pool, cfg.with_overrides({"cpg.feedback": form,
                                                  "cpg.feedback_gain": 0.0}))
        fed = simulate(pool, cfg.with_overrides({"cpg.feedback": form,
                                                 "cpg.feedback_gain": 1.0}))
        assert [r.fitness for r in zero] == plain
        assert [r.fitness for r in fed] != plain and all(r.valid for r in fed)


def _with_diagonal(genome: Genome, diagonal) -> Genome:
    weights = genome.weights.copy()
    np.fill_diagonal(weights, diagonal)
    return Genome(weights, genome.initial_state)


@pytest.mark.parametrize("form", ("contact_events", "contact_reset"))
def test_evolved_feedback_gains_are_the_genomes_self_weights_times_k(form):
    """``feedback_gains: evolved``: CPG i's gain is k w_ii, so a diagonal of zeros is no
    feedback, of ones the shared gain k, of minus ones -k, and a mixed diagonal gives each
    CPG its own (checked against the same creatures in one batch and alone)."""
    base = genomes(3, segments=2, seed=5)
    cfg = LabConfig().with_overrides({"body.segments": 2, "cpg.feedback": form,
                                      "cpg.feedback_gain": 0.5})
    evolved = cfg.with_value("cpg.feedback_gains", "evolved")

    def fitness(pool, config):
        return [r.fitness for r in simulate(pool, config)]

    plain = fitness(base, cfg.with_value("cpg.feedback", "none"))
    assert fitness([_with_diagonal(g, 0) for g in base], evolved) == plain
    assert fitness([_with_diagonal(g, 1) for g in base], evolved) == fitness(base, cfg)
    assert fitness([_with_diagonal(g, -1) for g in base], evolved) == \
        fitness(base, cfg.with_value("cpg.feedback_gain", -0.5))
    mixed = [_with_diagonal(g, d) for g, d in zip(base, ([1, 0, 0, -1], [0, 1, 1, 0],
                                                        [-1, -1, 1, 1]))]
    together = fitness(mixed, evolved)
    assert together == [fitness([g], evolved)[0] for g in mixed]
    assert len(set(together) | set(plain)) == 6  # each mixed diagonal is a gait of its own


def test_feedback_evolved_from_zero_starts_as_the_run_without_feedback_then_grows_some():
    """The first population is the one without feedback (same draws, self-weights cleared),
    so its fitness is the same; mutation then switches feedback on in some CPGs."""
    cfg = LabConfig().with_overrides({"body.segments": 2, "fitness.seconds": 5.0,
                                      "ga.population": 16, "ga.elites": 4,
                                      "ga.mutation_rate": 0.2, "ga.seed": 7,
                                      "cpg.feedback": "contact_events",
                                      "cpg.feedback_gain": 0.5})
    grown = GeneticAlgorithm(cfg.with_value("cpg.feedback_gains", "evolved_from_zero"))
    plain = GeneticAlgorithm(cfg.with_value("cpg.feedback", "none"))
    first = grown.ask()
    assert all((np.diag(g.weights) == 0).all() for g in first)
    others = plain.ask()
    off = ~np.eye(4, dtype=bool)
    assert all((g.weights[off] == h.weights[off]).all() for g, h in zip(first, others))
    fitness = [r.fitness for r in simulate(first, grown.config)]
    assert fitness == [r.fitness for r in simulate(others, plain.config)]
    grown.tell(fitness)
    for _ in range(3):
        genomes = grown.ask()
        grown.tell([r.fitness for r in simulate(genomes, grown.config)])
    switched_on = (np.diagonal(grown.weights, axis1=1, axis2=2) != 0).any(axis=1)
    assert 0 < switched_on.sum() < len(switched_on)


def test_the_gait_panels_network_rings_the_cpgs_with_an_evolved_reflex():
    from creepture_lab.lab.gait import network_svg, reflex_signs

    genome = _with_diagonal(genomes(1, segments=2)[0], [1, 0, -1, 0])
    cfg = LabConfig().with_overrides({"cpg.feedback": "contact_events",
                                      "cpg.feedback_gains": "evolved"})
    signs = reflex_signs(genome, cfg.cpg)
    assert signs is not None and signs.tolist() == [1, 0, -1, 0]
    svg = network_svg(genome, reflexes=signs)
    rings = re.findall(r'<circle class="reflex" [^>]*stroke="(#[0-9a-f]+)"', svg)
    assert rings == ["#2f9e44", "#e03131"] and "reflex (2 of 4)" in svg
    flipped = reflex_signs(genome, cfg.with_value("cpg.feedback_gain", -0.5).cpg)
    assert flipped is not None and flipped.tolist() == [-1, 0, 1, 0]  # k's sign too
    for shared in (cfg.with_value("cpg.feedback_gains", "shared"),
                   cfg.with_value("cpg.feedback", "none")):
        assert reflex_signs(genome, shared.cpg) is None
    assert 'class="reflex"' not in network_svg(genome)


def _history(path):
    with open(path / "history.csv") as f:
        return [{k: v for k, v in row.items() if k != "wall_seconds"} for row in csv.DictReader(f)]


def _one_two_and_resumed(tmp_path, config_text, population, elites, seed, generations):
    """Evolve a config on 1 worker, on 2, and on 2 cut short and resumed on 1: the three
    histories, which must be one (returned once), and the first run's best and the resumed
    run's best."""
    config = tmp_path / "config.yaml"
    config.write_text(config_text)
    args = ("evolve", "--config", config, "--segments", 2, "--population", population,
            "--elites", elites, "--seed", seed)
    for name, workers, gens in (("one", 1, generations), ("two", 2, generations),
                                ("cut", 2, generations - 2)):
        proc = run_cli(*args, "--generations", gens, "--workers", workers,
                       "--out", tmp_path / name)
        assert proc.returncode == 0, proc.stderr
    proc = run_cli("evolve", "--resume", tmp_path / "cut", "--generations", generations,
                   "--workers", 1)
    assert proc.returncode == 0, proc.stderr
    one = _history(tmp_path / "one")
    assert one == _history(tmp_path / "two") == _history(tmp_path / "cut")
    best, cut = (SavedGenome.from_yaml((tmp_path / name / "best.yaml").read_text())
                 for name in ("one", "cut"))
    assert best.genome == cut.genome and best.result == cut.result
    # the same drawn window and ground
    assert (best.config.fitness, best.config.world) == (cut.config.fitness, cut.config.world)
    replay = run_cli("replay", tmp_path / "one" / "best.yaml")
    assert "(identical)" in replay.stdout  # what the best was measured on is in its file
    return one, best, LabConfig.from_yaml((tmp_path / "one" / "config.yaml").read_text())


def test_random_window_is_the_same_for_1_and_2_workers_and_after_a_resume(tmp_path):
    one, best, saved = _one_two_and_resumed(
        tmp_path, "fitness: {window: random, min_seconds: 5.0, seconds: 15.0}\n", 16, 4, 9, 5)
    # every member is evaluated every generation: the window changes
    assert [int(r["evaluations"]) for r in one] == [16, 32, 48, 64, 80]
    assert saved.fitness.window == "random" and best.config.fitness.window == "fixed"


def test_random_windows_differ_between_generations():
    from creepture_lab.search.ga import GeneticAlgorithm

    cfg = LabConfig().with_overrides({"fitness.window": "random", "fitness.min_seconds": 10.0,
                                      "fitness.seconds": 60.0, "ga.population": 10,
                                      "ga.elites": 2})
    ga = GeneticAlgorithm(cfg)
    seconds = []
    for _ in range(6):
        asked = ga.ask()
        ev = ga.evaluation_config
        seconds.append(ev.fitness.seconds)
        assert ev.fitness.window == "fixed" and len(asked) == 10
        assert ev.fitness.scale == pytest.approx(60.0 / ev.fitness.seconds)
        assert ev.fitness_ticks * cfg.world.step == pytest.approx(ev.fitness.seconds)
        ga.tell(list(range(10)))
    assert len(set(seconds)) == 6 and all(10.0 <= s <= 60.0 for s in seconds)


def test_drawn_terrain_is_the_same_for_1_and_2_workers_and_after_a_resume(tmp_path):
    one, best, saved = _one_two_and_resumed(
        tmp_path, "world: {terrain: rough, terrain_draw: random}\nfitness: {seconds: 10.0}\n",
        12, 3, 4, 4)
    assert [int(r["evaluations"]) for r in one] == [12, 24, 36, 48]  # elites re-evaluated
    assert best.config.world.terrain_draw == "fixed" and best.config.world.terrain_seed != 0
    assert saved.world.terrain_draw == "random"


def test_drawn_terrains_differ_between_generations():
    from creepture_lab.search.ga import GeneticAlgorithm

    cfg = LabConfig().with_overrides({"world.terrain": "rough", "world.terrain_draw": "random",
                                      "fitness.seconds": 5.0, "ga.population": 6,
                                      "ga.elites": 2, "body.segments": 2})
    ga = GeneticAlgorithm(cfg)
    seeds, grounds = [], []
    x = np.linspace(50.0, 200.0, 40)  # past the starting pad
    for _ in range(4):
        asked = ga.ask()
        ev = ga.evaluation_config
        seeds.append(ev.world.terrain_seed)
        grounds.append(Terrain.of(ev.world, Layout.of(ev.body)).height(x))
        assert ev.world.terrain_draw == "fixed" and ev.fitness == cfg.fitness
        ga.tell(list(range(len(asked))))
    assert len(set(seeds)) == 4
    assert all(np.ptp(g) > 0.5 for g in grounds)
    assert not np.allclose(grounds[0], grounds[1]) and not np.allclose(grounds[1], grounds[2])
