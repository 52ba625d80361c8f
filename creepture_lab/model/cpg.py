"""The CPG network (paper eqs. 1-5, model.md eqs. 3-4), vectorised over a batch of creatures.

Per CPG i, neurons 1 (extensor) and 2 (flexor), with y_k = max(0, u_k):

    tau  du_k/dt = -u_k - w0 * y_other - beta * v_k + ue + s_k
    tau' dv_k/dt = -v_k + y_k
    s_k,i = 2 / (1 + exp(-(sum_{j != i} w_ij u_k,j) / num)) - 1
    Output_i = -m1 * y1 + m2 * y2

integrated with explicit Euler at the physics step. State is one array shaped
(4, batch, num) holding u1, u2, v1, v2, so each tick is a fixed couple of dozen numpy
operations whatever the batch size. Each creature's coupling sum (eqs. 3-4) is its own
small vector-matrix product, which numpy computes matrix by matrix in the same order for any
batch size or position, so a creature's numbers do not depend on its batch. How the coupling
sum and the sigmoid's exp are computed is ``numerics``'s (portable: the same bits anywhere).
"""

from __future__ import annotations

import numpy as np

from .config import CPGConfig
from .genome import Genome
from .numerics import PORTABLE, UNITS, Exp, Numerics


class CPGBatch:
    """The CPG networks of a batch of creatures, advanced one Euler tick at a time."""

    def __init__(self, weights: np.ndarray, initial_state: np.ndarray, cpg: CPGConfig,
                 dt: float, numerics: Numerics = PORTABLE) -> None:
        """``weights`` (batch, num, num) and ``initial_state`` (batch, num, 4 = u1 v1 u2 v2)."""
        batch, num, _ = weights.shape
        w = weights.astype(np.float64)
        w[:, np.arange(num), np.arange(num)] = 0.0  # eqs. 3-4 sum over j != i
        self._w = w
        # (4, batch, num): u1, u2, v1, v2, each a contiguous (batch, num) block.
        self.state = np.ascontiguousarray(initial_state[..., [0, 2, 1, 3]].transpose(2, 0, 1))
        self.num = num
        self._cfg = cpg
        self._kt = dt / cpg.tau
        self._kt_prime = dt / cpg.tau_prime
        self._s = np.empty((2, batch, num))
        self._tmp = np.empty((2, batch, num))
        # portable: the weights carry the -1/num of eqs. 3-4 and exp's 2048/ln2 (Exp.of_units),
        # and step is fused (_fused_step)
        self._fused = numerics.name == "portable"
        self._couple = numerics.coupler(w * (-UNITS / num) if self._fused else w)
        self._exp = Exp(self._s.shape).of_units if self._fused else \
            numerics.exp_into(self._s.shape)
        if self._fused:
            kt, ktp = self._kt, self._kt_prime
            self._y, self._d = np.empty((2, batch, num)), np.empty((batch, num))
            self._rates = np.empty((4, batch, num))
            self._decay = np.array([1 - kt, 1 - kt, 1 - ktp, 1 - ktp])[:, None, None]

    def coupling(self) -> np.ndarray:
        """s1, s2 (eqs. 3-4) as (2, batch, num)."""
        s = self._s
        self._couple(self.state[0:2], s)
        if not self._fused:
            s *= -1.0 / self.num
        self._exp(s, s)
        s += 1.0
        np.divide(2.0, s, out=s)
        s -= 1.0
        return s

    def step(self, feedback: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Advance one tick; return (Output, drive) from the state before the tick.

        Output (batch, num) is eq. 5; drive (batch, num) is |y2 - y1|, the paper's energy term.
        ``feedback`` (2, batch, num), if given, is added to the coupling input s.
        """
        if self._fused:
            return self._fused_step(feedback)
        c, tmp = self._cfg, self._tmp
        u, v = self.state[0:2], self.state[2:4]
        y = np.maximum(u, 0.0)
        output = c.m2 * y[1] - c.m1 * y[0]
        drive = np.abs(y[1] - y[0])
        du = self.coupling()
        if feedback is not None:
            du += feedback
        du += c.ue
        du -= u
        du -= np.multiply(y[::-1], c.w0, out=tmp)
        du -= np.multiply(v, c.beta, out=tmp)
        du *= self._kt
        np.subtract(y, v, out=tmp)
        tmp *= self._kt_prime
        u += du
        v += tmp
        return output, drive

    def _fused_step(self, feedback: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
        """The same Euler tick in fewer numpy calls (portable numerics: its own bits):

            u' = (1 - kt) u + 2 kt / (1 + e^z) + kt (ue - 1 + feedback) - kt w0 y_other
                 - kt beta v,     v' = (1 - kt') v + kt' y,

        with z = -sum_j w_ij u_j / num (computed in exp's units), kt = dt/tau, kt' = dt/tau'."""
        c, kt, state = self._cfg, self._kt, self.state
        y, d, z, rates = self._y, self._d, self._s, self._rates
        np.maximum(state[0:2], 0.0, out=y)
        np.subtract(y[1], y[0], out=d)
        output = d * c.m2 if c.m1 == c.m2 else c.m2 * y[1] - c.m1 * y[0]
        drive = np.abs(d)
        self._couple(state[0:2], z)
        self._exp(z, z)
        z += 1.0
        du = rates[0:2]
        np.divide(2.0 * kt, z, out=du)
        if feedback is not None:
            du += np.multiply(feedback, kt, out=z)
        du -= np.multiply(y[::-1], kt * c.w0, out=z)
        du -= np.multiply(state[2:4], kt * c.beta, out=z)
        du += kt * (c.ue - 1.0)
        np.multiply(y, self._kt_prime, out=rates[2:4])
        state *= self._decay
        state += rates
        return output, drive


def trace(genome: Genome, cpg: CPGConfig, steps: int, dt: float,
          numerics: Numerics = PORTABLE) -> np.ndarray:
    """Output_i (eq. 5) of one genome's CPG network for ``steps`` ticks, no physics:
    (steps, num)."""
    net = CPGBatch(genome.weights[None], genome.initial_state[None], cpg, dt, numerics)
    out = np.empty((steps, genome.num))
    for t in range(steps):
        out[t] = net.step()[0][0]
    return out
