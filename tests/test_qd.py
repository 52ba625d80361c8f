"""MAP-Elites (search.algorithm: map-elites): the descriptors against hand-computed values,
the same archive whatever evaluates it, resume after SIGKILL, the archive file through
Repertoire, replay of a cell, and one-line errors for bad settings."""

from __future__ import annotations

import copy
import io
import json
import math
import signal
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import ROOT, main_cli, run_cli, wait_until
from test_faults import checkpoints_seen, fitness_columns, kill_all, start
from test_stops import rows, stop_and_check
from test_stops import start as start_in_session

import creepture_lab as cl
from creepture_lab.model.config import LEGACY_EMITTER
from creepture_lab.model.descriptors import (
    FREQUENCY_MAX,
    NAMES,
    describe,
    dominant_frequency,
    duty_factor,
)
from creepture_lab.model.simulation import Evaluation
from creepture_lab.model.yamlio import dump_yaml
from creepture_lab.search.ga import mutate_genes

pytest.importorskip("ribs")

BODY = cl.LabConfig().body
SMALL = {"body.segments": 2, "fitness.seconds": 3.0, "ga.generations": 4, "ga.seed": 7,
         "search.algorithm": "map-elites", "search.initial": 16, "search.batch": 8,
         "search.cells_x": 6, "search.cells_y": 5}


def small(**overrides: object) -> cl.LabConfig:
    return cl.LabConfig().with_overrides({**SMALL, **overrides})


def evolve(config: cl.LabConfig, out: Path, evaluator: cl.Evaluator | None = None) -> Path:
    with cl.Evolution(config, evaluator or cl.LocalEvaluator(), out) as run:
        run.run()
    return out


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory) -> Path:
    return evolve(small(), tmp_path_factory.mktemp("qd") / "run")


# --- the descriptors ------------------------------------------------------------------------

def test_duty_factor_of_a_made_up_contact_array():
    ticks = 200
    contacts = np.zeros((ticks, 4), dtype=bool)
    contacts[:60, 0] = True    # back half: 30 % and 50 %
    contacts[::2, 1] = True
    contacts[:20, 2] = True    # front half: 10 % and 90 %
    contacts[20:, 3] = True
    assert duty_factor(contacts[:, :2]) == pytest.approx(0.4)
    values = describe(contacts, np.zeros((ticks, 4)), np.full((ticks, 2), 3.0), 1 / 60, BODY)
    got = dict(zip(NAMES, values))
    assert got["front_duty"] == pytest.approx(0.5) and got["back_duty"] == pytest.approx(0.4)
    assert got["height"] == pytest.approx(3.0 / (2 * BODY.radius))  # 3 over a diameter of 4
    assert got["frequency"] == 0.0 and got["swing"] == 0.0  # nothing moves


def test_dominant_frequency_of_sines_with_drift():
    dt, ticks = 1 / 60, 1201  # a 20 s window
    t = np.arange(ticks) * dt
    bin_width = 1 / (ticks * dt)
    strong = 0.8 * np.sin(2 * np.pi * 0.45 * t + 1.0)
    weak = 0.2 * np.sin(2 * np.pi * 1.3 * t)
    angles = np.stack([strong + 0.05 * t, strong + weak, 0.5 * np.sin(2 * np.pi * 0.45 * t),
                       weak], axis=1)  # a drift does not count; the strongest rhythm wins
    assert abs(dominant_frequency(angles, dt) - 0.45) <= bin_width / 2
    assert abs(dominant_frequency(weak[:, None], dt) - 1.3) <= bin_width / 2
    assert dominant_frequency(np.ones((ticks, 2)), dt) == 0.0
    swing = dict(zip(NAMES, describe(np.zeros((ticks, 4), bool), angles, np.ones((ticks, 2)),
                                     dt, BODY)))
    assert swing["frequency"] == dominant_frequency(angles, dt) / FREQUENCY_MAX
    expected = np.mean([a.std() for a in angles.T]) / math.radians(BODY.joint_limit)
    assert swing["swing"] == pytest.approx(expected)


def test_descriptors_of_a_real_gait_are_what_its_recording_says():
    saved = cl.load_genome(ROOT / "tests" / "data" / "gait-2-segments.yaml")
    pytest.importorskip("Box2D")
    config = saved.config.with_value("search.algorithm", "map-elites")
    result = cl.simulate([saved.genome], config, record=True)[0]
    plain = cl.simulate([saved.genome], saved.config)[0]
    assert plain.descriptors == {} and plain.fitness == result.fitness  # bit for bit
    # (the stored fitness is another machine's: its CPG's last bits differ here)
    assert result.fitness == pytest.approx(saved.result["fitness"], rel=1e-12)
    ticks = config.fitness_ticks + 1
    contacts = result.contacts[:ticks]
    angles = result.joint_angles[:ticks]
    beams = result.frames[:ticks, cl.Layout.of(config.body).beams, 1]  # flat ground: y = 0
    x = angles - np.array([np.polyval(np.polyfit(np.arange(ticks), a, 1), np.arange(ticks))
                           for a in angles.T]).T
    power = (np.abs(np.fft.rfft(x * np.hanning(ticks)[:, None], axis=0)) ** 2).sum(axis=1)
    peak = np.fft.rfftfreq(ticks, config.world.step)[1 + int(np.argmax(power[1:]))]
    by_hand = {"front_duty": contacts[:, 2:].sum() / contacts[:, 2:].size,
               "back_duty": contacts[:, :2].sum() / contacts[:, :2].size,
               "frequency": min(peak / FREQUENCY_MAX, 1.0),
               "height": min(beams.mean() / (2 * config.body.radius), 1.0),
               "swing": min(angles.std(axis=0).mean() / math.radians(config.body.joint_limit),
                            1.0)}
    assert set(result.descriptors) == set(NAMES)
    for name, value in by_hand.items():
        assert result.descriptors[name] == pytest.approx(value, abs=1e-12), name
    assert 0.0 < result.descriptors["front_duty"] < 1.0 and \
        0.0 < result.descriptors["frequency"] < 1.0


def test_descriptors_do_not_depend_on_the_batch():
    config = small(**{"fitness.seconds": 5.0})
    rng = np.random.default_rng(3)
    genomes = [cl.Genome.random(2, rng) for _ in range(7)]
    together = cl.simulate(genomes, config)
    alone = [cl.simulate([g], config)[0] for g in genomes[::-1]][::-1]
    assert [r.descriptors for r in together] == [r.descriptors for r in alone]
    assert all(len(r.descriptors) == len(NAMES) for r in together if r.valid)


# --- the run --------------------------------------------------------------------------------

def same_map_on_1_and_2_workers(config: cl.LabConfig, tmp_path: Path) -> None:
    """The run in this process and on 2 worker processes: the same files, byte for byte."""
    if config.body.engine == "box2d":
        pytest.importorskip("Box2D")
    one = evolve(config, tmp_path / "one")
    with cl.ProcessEvaluator(2) as pool:
        two = evolve(config, tmp_path / "two", pool)
    for name in ("archive.npz", "best.yaml", "generations.bin"):
        assert (one / name).read_bytes() == (two / name).read_bytes(), name
    assert fitness_columns(one) == fitness_columns(two)
    assert len(cl.Repertoire.load(one)) > 0


@pytest.mark.parametrize("engine", ("pymunk", "box2d"))
def test_the_archive_is_the_same_on_1_and_2_workers(tmp_path, engine):
    same_map_on_1_and_2_workers(small(**{"body.engine": engine, "ga.generations": 3}),
                                tmp_path)


def test_the_archive_is_the_same_on_a_dask_cluster(tmp_path, run_dir):
    pytest.importorskip("distributed")
    with cl.make_evaluator(2, "local") as dask:
        evolve(small(), tmp_path / "dask", dask)
    assert (tmp_path / "dask" / "archive.npz").read_bytes() == \
        (run_dir / "archive.npz").read_bytes()


QD_GRID = ["--segments", "2", "--algorithm", "map-elites", "--cells", "8,6", "--initial", "24",
           "--batch", "16", "--seed", "11", "--workers", "2"]
QD_RUN = [*QD_GRID, "--generations", "8"]


def test_resume_after_sigkill_equals_an_uninterrupted_run(tmp_path):
    config = tmp_path / "short.yaml"
    config.write_text("fitness: {seconds: 5.0}\n")
    args = ["evolve", *QD_RUN, "--config", config]
    reference = tmp_path / "reference"  # uninterrupted: in this process, the same main()
    done = main_cli(*args, "--out", reference)
    assert done.returncode == 0, done.stderr
    out = tmp_path / "killed"
    proc = start([*args, "--out", out])
    checkpoints_seen(out, 3)
    kill_all(proc)  # the run and its workers, somewhere after generation 3
    assert len(fitness_columns(out)) - 1 < 8
    proc = start(["evolve", "--resume", out, "--workers", "1"])
    assert proc.wait(timeout=300) == 0, proc.stderr.read()
    assert fitness_columns(out) == fitness_columns(reference)
    for name in ("archive.npz", "best.yaml"):
        assert (out / name).read_bytes() == (reference / name).read_bytes(), name
    history = cl.read_history(out / "history.csv")
    assert [r.coverage for r in history] == \
        [r.coverage for r in cl.read_history(reference / "history.csv")]


def test_a_signal_stops_a_map_elites_run_cleanly_and_it_resumes(tmp_path):
    out = tmp_path / "run"
    proc, err = start_in_session(tmp_path, "evolve", *QD_GRID, "--generations", "500",
                                 "--out", out)
    wait_until(lambda: out.exists() and rows(out) >= 2, 120, what="two generations")
    last = stop_and_check(proc, err, signal.SIGTERM)  # exit 143 within 5 s, no process left
    assert f"creepture-lab evolve --resume {out}" in last
    with cl.Evolution.resume(out, cl.LocalEvaluator()) as run:
        assert len(run.history) == run.generation >= 2
        assert len(cl.Repertoire.load(out)) == len(run.search.fitness)


def test_the_run_directory_and_the_archive_through_repertoire(run_dir):
    history = cl.read_history(run_dir / "history.csv")
    header = (run_dir / "history.csv").read_text().splitlines()[0].split(",")
    assert header[-2:] == ["coverage", "qd_score"] and len(history) == 4
    with cl.Evolution.resume(run_dir, cl.LocalEvaluator()) as run:
        archive = run.search.archive  # what pyribs holds
        data = archive.data()
    repertoire = cl.Repertoire.load(run_dir)
    assert cl.Repertoire.load(run_dir / "archive.npz").fitness.tolist() == \
        repertoire.fitness.tolist()
    assert len(repertoire) == len(archive) and repertoire.dims == (6, 5)
    order = np.argsort(data["index"])
    assert repertoire.cells.tolist() == archive.int_to_grid_index(data["index"][order]).tolist()
    assert repertoire.fitness.tolist() == data["objective"][order].tolist()
    assert repertoire.measures.tolist() == data["measures"][order].tolist()
    for row, cell in enumerate(map(tuple, repertoire.cells.tolist())):
        solution = data["solution"][order][row]
        genome = repertoire.genome(cell)
        assert genome.weights.ravel().tolist() == solution[:16].tolist()
        assert genome.initial_state.ravel().tolist() == solution[16:].tolist()
    grid = repertoire.fitness_map()
    assert np.isfinite(grid).sum() == len(repertoire)
    assert history[-1].coverage == repertoire.coverage == len(repertoire) / 30
    assert history[-1].qd_score == repertoire.qd_score
    assert history[-1].best_fitness == repertoire.fitness.max() == np.nanmax(grid)
    best = cl.load_genome(run_dir / "best.yaml")
    assert best.genome == repertoire.genome(repertoire.best_cell())
    saved = repertoire.saved(repertoire.best_cell())
    # the same result, but for the stretch of settings best.yaml names (a cell has none)
    assert cl.SavedGenome.from_yaml(saved.to_yaml()).result == \
        {k: v for k, v in best.result.items() if k != "stretch"}


def test_replay_of_a_cell_gives_its_stored_fitness(run_dir):
    repertoire = cl.Repertoire.load(run_dir)
    cells = [tuple(c) for c in repertoire.cells.tolist()]
    results = cl.simulate([repertoire.genome(c) for c in cells], repertoire.config)
    assert [r.fitness for r in results] == repertoire.fitness.tolist()
    assert [[r.descriptors[n] for n in NAMES] for r in results] == \
        repertoire.descriptors.tolist()
    i, j = cells[-1]
    proc = run_cli("replay", run_dir, "--cell", f"{i},{j}", "--json", "--seconds", "3")
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout)["fitness"] == repertoire.fitness[-1]
    text = run_cli("replay", run_dir, "--cell", f"{i},{j}", "--seconds", "3").stdout
    assert "(identical)" in text and "front_duty" in text


def test_a_map_elites_run_keeps_its_grid_and_has_no_favourites(tmp_path):
    with cl.Evolution(small(), cl.LocalEvaluator(), tmp_path / "run") as run:
        run.step()
        run.set_config(run.config.with_overrides({"ga.generations": 9, "search.batch": 4,
                                                  "ga.mutation_rate": 0.2}))
        assert len(run.search.ask()) == 4
        for key, value in (("search.cells_x", 7), ("fitness.gamma", 0.5),
                           ("search.descriptor_y", "height")):
            with pytest.raises(cl.ConfigError, match="start a new run"):
                run.set_config(run.config.with_value(key, value))
        with pytest.raises(cl.ConfigError, match="no"):
            run.favour([0])


# --- the emitter ----------------------------------------------------------------------------

def filled_map(**overrides: object):
    """A MapElites whose archive holds elites of made-up fitness and descriptors."""
    from creepture_lab.search.mapelites import MapElites

    search = MapElites(small(**{"search.initial": 60, "search.batch": 200, **overrides}))
    asked = search.ask()
    rng = np.random.default_rng(5)
    extras = [Evaluation(float(f), 1.0, 1.0, descriptors=dict(zip(NAMES, rng.random(5))))
              for f in rng.normal(size=len(asked))]
    search.tell([e.fitness for e in extras], extras)
    assert len(search.fitness) >= 15
    return search


def flat(weights: np.ndarray, states: np.ndarray) -> np.ndarray:
    return np.concatenate([weights.reshape(len(weights), -1).astype(np.float64),
                           states.reshape(len(states), -1)], axis=1)


def asked_rows(search) -> np.ndarray:
    asked = search.ask()
    return flat(np.array([g.weights for g in asked]), np.array([g.initial_state for g in asked]))


def elite_rows(search) -> tuple[np.ndarray, np.ndarray]:
    """The elites as flat rows in cell-index order (the emitter's), and their fitness."""
    elites = search._elites()
    return flat(elites.weights, elites.states), elites.fitness


@pytest.mark.parametrize("kind", ("npoint", "original"))
def test_a_crossover_child_takes_each_gene_from_one_of_its_two_parents(kind):
    search = filled_map(**{"search.emitter": "crossover", "ga.mutation_rate": 0.0,
                           "ga.crossover": kind})
    parents, _ = elite_rows(search)
    children = asked_rows(search)
    crossed = 0
    for child in children:
        same = child[None, :] == parents            # (elites, genes)
        # the states are continuous: each equals the state of one elite only
        pair = [(a, b) for a in range(len(parents)) for b in range(a, len(parents))
                if (same[a] | same[b]).all()]
        assert pair, "a child with a gene from neither of two elites"
        crossed += not same.all(axis=1).any()      # a copy of no single elite
    assert crossed > len(children) / 3


def test_a_tournament_favours_the_fittest_elites():
    def parents_of(**overrides: object) -> np.ndarray:
        search = filled_map(**{"ga.mutation_rate": 0.0, "search.emitter": "mutation",
                               **overrides})
        parents, fitness = elite_rows(search)
        children = asked_rows(search)
        rows = [int(np.flatnonzero((parents == c).all(axis=1))[0]) for c in children]
        return fitness[rows] - fitness.max()

    uniform, two, eight = (parents_of(**{"search.tournament": k}) for k in (1, 2, 8))
    assert uniform.mean() < two.mean() < eight.mean()
    assert len(set(uniform.tolist())) > len(set(eight.tolist()))
    assert (parents_of(**{"search.tournament": 10_000}) == 0).all()  # always the best


def test_the_mutation_emitter_draws_what_it_drew_before_tournaments_existed():
    search = filled_map(**{"search.emitter": "mutation", "search.tournament": 1,
                           "ga.mutation_rate": 0.2})
    parents, _ = elite_rows(search)
    rng = copy.deepcopy(search.rng)
    picked = parents[rng.integers(0, len(parents), size=200)]  # the first emitter, by hand
    weights, states, _ = mutate_genes(picked, search.config.num ** 2, search.config.ga, rng)
    assert np.array_equal(asked_rows(search), np.concatenate([weights, states], axis=1))


def without_emitter_keys(text: str) -> str:
    """A config file as written before search.emitter and search.tournament existed."""
    data = cl.LabConfig.from_yaml(text).to_dict()
    for key in LEGACY_EMITTER:
        del data["search"][key]
    return dump_yaml(data)


def test_a_config_written_before_the_emitter_keys_keeps_the_emitter_it_ran_with():
    new = small(**{"search.emitter": "crossover", "search.tournament": 4})
    old = cl.LabConfig.from_yaml(without_emitter_keys(new.to_yaml()))
    assert (old.search.emitter, old.search.tournament) == ("mutation", 1)
    assert old == new.with_overrides({"search.emitter": "mutation", "search.tournament": 1})
    # a config file that sets some search keys takes the defaults for the others
    partial = cl.LabConfig.from_yaml("search: {algorithm: map-elites, batch: 70}")
    default = cl.LabConfig().search
    assert (partial.search.emitter, partial.search.tournament) == \
        (default.emitter, default.tournament)


def test_a_run_from_before_the_emitter_keys_resumes_bit_for_bit(tmp_path):
    config = small(**{"search.emitter": "mutation", "search.tournament": 1,
                      "ga.generations": 5})
    reference = evolve(config, tmp_path / "reference")
    out = tmp_path / "old"
    with cl.Evolution(config, cl.LocalEvaluator(), out) as run:
        run.step()
        run.step()
    # make it a run directory of before: its config.yaml and its checkpoint's configs
    (out / "config.yaml").write_text(without_emitter_keys((out / "config.yaml").read_text()))
    with np.load(out / "checkpoint.npz") as data:
        arrays = {k: data[k] for k in data.files}
    meta = json.loads(str(arrays["meta"]))
    meta["config"] = without_emitter_keys(meta["config"])
    meta["best_config"] = without_emitter_keys(meta["best_config"])
    arrays["meta"] = np.array(json.dumps(meta))
    buf = io.BytesIO()
    np.savez(buf, **arrays)
    (out / "checkpoint.npz").write_bytes(buf.getvalue())
    with cl.Evolution.resume(out, cl.LocalEvaluator()) as run:
        run.run()
    assert fitness_columns(out) == fitness_columns(reference)
    for name in ("archive.npz", "best.yaml"):
        assert (out / name).read_bytes() == (reference / name).read_bytes(), name


# --- bad settings ---------------------------------------------------------------------------

def one_line_error(capsys, *args: object) -> str:
    proc = main_cli(*args)
    assert proc.returncode == 2
    err = proc.stderr.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: "), err
    return err[0]


@pytest.mark.parametrize("args, fragment", [
    (["--descriptors", "front_duty"], "--descriptors must be two names"),
    (["--descriptors", "height,height"], "must differ"),
    (["--descriptors", "speed,height"], "search.descriptor_x must be one of"),
    (["--cells", "0"], "search.cells_x must be in [1, 1000]"),
    (["--cells", "200,200"], "at most 10000"),
    (["--cells", "3x3"], "--cells must be N"),
    (["--batch", "0"], "search.batch must be in"),
    (["--initial", "100000"], "search.initial must be in"),
    (["--emitter", "isoline"], "search.emitter must be one of mutation, crossover"),
    (["--tournament", "0"], "search.tournament must be in [1, 10000]"),
    (["--tournament", "2.5"], "invalid int value"),
])
def test_bad_map_elites_settings_are_one_line_errors(capsys, tmp_path, args, fragment):
    line = one_line_error(capsys, "evolve", "--algorithm", "map-elites", *args, "--out",
                          tmp_path / "x")
    assert fragment in line and not (tmp_path / "x").exists()


def test_other_bad_settings_are_one_line_errors(capsys, tmp_path, run_dir):
    for flag, value in (("--batch", "5"), ("--emitter", "crossover"), ("--tournament", "2")):
        assert "map-elites settings; add --algorithm map-elites" in \
            one_line_error(capsys, "evolve", flag, value, "--out", tmp_path / "x")
    config = tmp_path / "random.yaml"
    config.write_text("search: {algorithm: map-elites}\nworld: {terrain_draw: random}\n")
    assert "needs fitness.window and world.terrain_draw fixed" in \
        one_line_error(capsys, "evolve", "--config", config, "--out", tmp_path / "x")
    assert "only --resume" in one_line_error(capsys, "evolve", "--resume", run_dir,
                                             "--cells", "4")
    assert "is off the 6 x 5 grid" in one_line_error(capsys, "replay", run_dir, "--cell", "6,0")
    empty = next((i, j) for i in range(6) for j in range(5)
                 if np.isnan(cl.Repertoire.load(run_dir).fitness_map()[i, j]))
    assert "is empty" in one_line_error(capsys, "replay", run_dir, "--cell",
                                        f"{empty[0]},{empty[1]}")
    assert "no archive.npz" in one_line_error(capsys, "replay", tmp_path, "--cell", "0,0")
    assert "needs a map-elites run directory" in \
        one_line_error(capsys, "replay", run_dir / "best.yaml", "--cell", "0,0")
    assert "--cell must be I,J" in one_line_error(capsys, "replay", run_dir, "--cell", "a")


def test_without_pyribs_map_elites_is_one_line_saying_how_to_install(monkeypatch, tmp_path):
    monkeypatch.delitem(sys.modules, "creepture_lab.search.mapelites", raising=False)
    for name in ("ribs", "ribs.archives", "ribs.emitters"):
        monkeypatch.setitem(sys.modules, name, None)
    with pytest.raises(cl.ConfigError, match=r"pip install 'creepture-lab\[qd\]'"):
        cl.Evolution(small(), cl.LocalEvaluator(), tmp_path / "x")
    assert not (tmp_path / "x").exists()
