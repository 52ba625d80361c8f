"""Map-guided trial and error (adapt.py) on maps whose damaged fitness is known."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("sklearn")

from creepture_lab import CreeptureError
from creepture_lab.adapt import exhaustive, map_guided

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
    assert whole.reason.startswith("a trial reached 0.9")


def test_an_empty_repertoire_is_one_clear_error():
    with pytest.raises(CreeptureError, match="no filled cell"):
        map_guided(np.zeros((0, 2)), np.zeros(0), lambda c: 0.0)
    with pytest.raises(CreeptureError, match="no filled cell"):
        exhaustive(0, lambda c: 0.0)
