"""Map-guided trial and error (adapt.py) on maps whose damaged fitness is known."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("sklearn")

from creepture_lab import CreeptureError
from creepture_lab.workflows.adapt import exhaustive, map_guided

GRID = np.stack(np.meshgrid(np.linspace(0, 1, 10), np.linspace(0, 1, 10)), -1).reshape(-1, 2)
# the undamaged map: one family of gaits best, around (0.7, 0.6)
PRIOR = 100 * np.exp(-((GRID[:, 0] - 0.7) ** 2 + (GRID[:, 1] - 0.6) ** 2) / 0.1) + 20
# the damage costs the gaits with a high first descriptor most (a smooth step at 0.5)
DAMAGED = PRIOR * (1 - 0.8 / (1 + np.exp(-(GRID[:, 0] - 0.5) / 0.2)))


def counted(values):
    calls = []

    def trial(cell):
        calls.append(cell)
        return float(values[cell])
    return trial, calls


def test_adapt_finds_the_cell_brute_force_finds_in_fewer_trials():
    trial, calls = counted(DAMAGED)
    found = map_guided(GRID, PRIOR, trial, length_scale=0.15, alpha=0.99)
    brute = exhaustive(len(GRID), counted(DAMAGED)[0])
    assert brute.best.cell == int(np.argmax(DAMAGED)) and brute.count == 100
    assert found.best.cell == brute.best.cell and found.best.fitness == brute.best.fitness
    assert found.count <= 10 and calls == [t.cell for t in found.trials]
    assert len(set(calls)) == len(calls)  # no cell tried twice
    # the map's own best is where it starts: the prior is the first guess
    assert found.trials[0].cell == int(np.argmax(PRIOR))
    assert found.trials[0].predicted == pytest.approx(PRIOR.max())


def test_adapt_stops_at_its_trial_budget_and_on_an_undamaged_body_at_once():
    trial, calls = counted(np.zeros(len(GRID)))  # nothing works: never good enough
    out = map_guided(GRID, PRIOR, trial, max_trials=7)
    assert out.count == 7 == len(calls) and out.reason == "7 trials"
    whole = map_guided(GRID, PRIOR, counted(PRIOR)[0])  # no damage: the map is right
    assert whole.count == 1 and whole.best.cell == int(np.argmax(PRIOR))
    assert whole.reason.startswith("a trial reached 1 of the best prediction")


def test_an_empty_repertoire_is_one_clear_error():
    with pytest.raises(CreeptureError, match="no filled cell"):
        map_guided(np.zeros((0, 2)), np.zeros(0), lambda c: 0.0)
    with pytest.raises(CreeptureError, match="no filled cell"):
        exhaustive(0, lambda c: 0.0)


# --- on a real (small) repertoire, through the command line ---------------------------------

@pytest.fixture(scope="module")
def repertoire_dir(tmp_path_factory):
    pytest.importorskip("ribs")
    import creepture_lab as cl

    config = cl.LabConfig().with_overrides({
        "body.segments": 2, "fitness.seconds": 3.0, "ga.generations": 4, "ga.seed": 7,
        "search.algorithm": "map-elites", "search.initial": 16, "search.batch": 8,
        "search.cells_x": 6, "search.cells_y": 5})
    out = tmp_path_factory.mktemp("adapt") / "run"
    with cl.Evolution(config, cl.LocalEvaluator(), out) as run:
        run.run()
    return out


def adapt_json(capsys, *args):
    import json

    from creepture_lab.cli.main import main

    assert main(["adapt", *map(str, args), "--json", "--workers", "1"]) == 0
    return json.loads(capsys.readouterr().out)


def test_adapt_finds_a_cell_whose_replay_on_the_damaged_body_agrees(capsys, repertoire_dir,
                                                                    tmp_path):
    import creepture_lab as cl

    rep = cl.Repertoire.load(repertoire_dir)
    found = adapt_json(capsys, repertoire_dir, "--damage", "dead:4", "--max-trials", 5,
                       "--save", tmp_path / "found.yaml")
    every = adapt_json(capsys, repertoire_dir, "--damage", "dead:4", "--every-elite")
    assert 1 <= found["trials"] <= 5 and every["trials"] == len(rep)
    assert every["fitness"] >= found["fitness"]  # the baseline tried them all
    cell = tuple(found["cell"])
    damaged = rep.config.with_value("body.damage", "dead:4")
    again = cl.simulate([rep.genome(cell)], damaged)[0]
    assert again.fitness == found["fitness"] and again.distance == found["distance"]
    saved = cl.load_genome(tmp_path / "found.yaml")
    assert saved.config.body.damage == "dead:4" and saved.result["fitness"] == found["fitness"]


def test_adapt_refuses_a_bad_damage_and_a_run_without_a_map(capsys, repertoire_dir, tmp_path):
    from creepture_lab.cli.main import main

    for args, says in ((["adapt", repertoire_dir, "--damage", "dead:9"], "no joint 9"),
                       (["adapt", tmp_path, "--damage", "dead:1"], "has no archive.npz"),
                       (["adapt", repertoire_dir, "--damage", "dead:1", "--alpha", "2"],
                        "--alpha must be in (0, 1]")):
        try:
            code = main([str(a) for a in args])
        except SystemExit as exit:
            code = exit.code
        err = capsys.readouterr().err.strip().splitlines()
        assert code == 2 and len(err) == 1 and says in err[0], err
