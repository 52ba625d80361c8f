import math

import numpy as np
import pytest

from creepture_lab.model.config import LabConfig
from creepture_lab.model.cpg import trace
from creepture_lab.model.genome import Genome
from creepture_lab.model.numerics import NATIVE, PORTABLE

CPG = LabConfig().cpg
DT = 1 / 60


def reference_outputs(genome: Genome, steps: int) -> np.ndarray:
    """Eqs. 1-5 of model.md as a plain loop over Python floats."""
    c, n = CPG, genome.num
    w = genome.weights.tolist()
    u1, v1, u2, v2 = (genome.initial_state[:, k].tolist() for k in range(4))
    rows = []
    for _ in range(steps):
        y1 = [max(0.0, x) for x in u1]
        y2 = [max(0.0, x) for x in u2]
        rows.append([-c.m1 * y1[i] + c.m2 * y2[i] for i in range(n)])
        s1 = [2 / (1 + math.exp(-sum(w[i][j] * u1[j] for j in range(n) if j != i) / n)) - 1
              for i in range(n)]
        s2 = [2 / (1 + math.exp(-sum(w[i][j] * u2[j] for j in range(n) if j != i) / n)) - 1
              for i in range(n)]
        u1, v1, u2, v2 = (
            [u1[i] + DT / c.tau * (-u1[i] - c.w0 * y2[i] - c.beta * v1[i] + c.ue + s1[i])
             for i in range(n)],
            [v1[i] + DT / c.tau_prime * (-v1[i] + y1[i]) for i in range(n)],
            [u2[i] + DT / c.tau * (-u2[i] - c.w0 * y1[i] - c.beta * v2[i] + c.ue + s2[i])
             for i in range(n)],
            [v2[i] + DT / c.tau_prime * (-v2[i] + y2[i]) for i in range(n)],
        )
    return np.array(rows)


@pytest.mark.parametrize("numerics", [NATIVE, PORTABLE], ids=["native", "portable"])
def test_trace_matches_the_equations(numerics):
    rng = np.random.default_rng(42)
    for segments in (1, 2, 4):
        g = Genome.random(segments, rng)
        got = trace(g, CPG, 600, DT, numerics)
        want = reference_outputs(g, 600)
        assert got.shape == (600, 2 * segments)
        # outputs of size ~500 after 600 ticks of a chaotic network: last bits grow
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-11)
        assert np.abs(got).max() > 10  # it does something


def test_diagonal_weights_are_ignored():
    g = Genome.random(2, np.random.default_rng(3))
    w = g.weights.copy()
    np.fill_diagonal(w, 1 - np.diag(w))  # change every self-weight
    other = Genome(np.clip(w, -1, 1), g.initial_state)
    assert np.array_equal(trace(g, CPG, 300, DT), trace(other, CPG, 300, DT))


def test_lone_cpg_oscillates_with_a_stable_period():
    g = Genome(np.zeros((2, 2), int), np.array([[0.5, 0, -0.2, 0.1], [0.1, 0.2, 0.3, -0.4]]))
    out = trace(g, CPG, 60 * 60, DT)[:, 0]
    rising = np.flatnonzero((out[:-1] < 0) & (out[1:] >= 0))
    # linear interpolation of each upward zero crossing
    t = (rising + out[rising] / (out[rising] - out[rising + 1])) * DT
    periods = np.diff(t)[5:]
    assert len(periods) > 20
    assert 1.7 < periods.mean() < 1.95          # about 1.82 s with Table 1's constants
    assert periods.std() < 1e-3
    assert out[1800:].max() > 150 and out[1800:].min() < -150  # amplitude about 181 rad/s
