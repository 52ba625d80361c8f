"""Sensory feedback into the CPGs (beyond the paper; ``cpg.feedback``), with gain k.

Each form but the last gives CPG i a signal f_i added to its two coupling inputs with
opposite signs,

    s1_i += k f_i        s2_i -= k f_i

so a positive f excites the extensor (y1) and inhibits the flexor (y2), as contact and stretch
reflexes do in Taga's and Kimura's models. The forms:

- ``contact``: f_i = 2 c_i - 1, with c_i = 1 while joint i's circle touches the ground. A
  steady level: at rest it is a constant bias, which for k above about 0.3 stops a lone CPG.
- ``contact_events``: f_i is a pulse at each touch-down (+1) and lift-off (-1) that decays
  with time constant tau_f:  tau_f df_i/dt = -f_i,  f_i += c_i(t) - c_i(t - dt). A foot that
  rests, or stays in the air, gives nothing: only the rhythm of contacts resets the phase.
- ``joint_angle``: f_i = theta_i - theta_bar_i, the joint angle (circle minus beam, rad) less
  its own slow average (tau_f dtheta_bar/dt = theta - theta_bar): a stretch reflex with a
  washout, so a joint held still at any angle gives nothing either.
- ``joint_position``: f_i = theta_i, the joint angle itself: a stretch reflex without the
  washout, so it pulls against a slow drift of the joint too. A creature resting in its
  starting pose (every theta_i = 0) gets nothing; one held bent gets a steady bias.
- ``contact_reset``: no input; a phase reset. At each touch-down of joint i's circle
  (c_i from 0 to 1) CPG i's state x_i = (u1, u2, v1, v2) jumps a fraction k of the way to
  a reset state x0_i,  x_i += k (x0_i - x_i),  with x0_i the genome's own starting state of
  CPG i (which the GA evolves, so evolution chooses the phase a touch-down sets); with a
  negative gain, that state with its two neurons swapped (the opposite phase). |k| <= 1;
  k = 1 sets the phase outright. As with events, a resting foot gives nothing. After the
  phase-resetting models of Aoi and Tsuchiya.

With ``feedback_gains: evolved`` CPG i's gain is k w_ii instead of k: the genome's self-weight,
which eqs. 3-4 leave out of the coupling, is crossed and mutated like every weight, so
evolution chooses per CPG an excitatory (+k), inhibitory (-k) or absent (0) reflex;
``evolved_from_zero`` starts every w_ii at 0 (the GA's first population), so a reflex appears
only where a mutation that brings it is selected.

References: G. Taga, Y. Yamaguchi, H. Shimizu (1991), "Self-organized control of bipedal
locomotion by neural oscillators in unpredictable environment", Biol. Cybern. 65; H. Kimura,
Y. Fukuoka, A. H. Cohen (2007), "Adaptive dynamic walking of a quadruped robot on natural
ground based on biological concepts", Int. J. Robotics Research 26(5); S. Aoi, K. Tsuchiya
(2005), "Locomotion control of a biped robot using nonlinear oscillators", Autonomous Robots
19(3).
"""

from __future__ import annotations

import numpy as np

from .config import CPGConfig
from .numerics import PORTABLE, Numerics


class Feedback:
    """The feedback signal of a batch of CPG networks, tick by tick."""

    def __init__(self, cpg: CPGConfig, dt: float, weights: np.ndarray,
                 state: np.ndarray | None = None, numerics: Numerics = PORTABLE) -> None:
        """``weights`` (batch, num, num): the creatures' w_ij, whose diagonal scales each
        CPG's gain unless ``cpg.feedback_gains`` is ``shared``. ``state``: the CPG network's
        live (4, batch, num) state, still at its start; ``contact_reset`` writes into it."""
        batch, num, _ = weights.shape
        self.form = cpg.feedback
        self.gain: float | np.ndarray = cpg.feedback_gain
        if cpg.feedback_gains != "shared":
            self.gain = cpg.feedback_gain * np.diagonal(weights, axis1=1, axis2=2).astype(
                np.float64)
        self._decay = numerics.scalar_exp(-dt / cpg.feedback_tau)
        self._out = np.zeros((2, batch, num))
        self._memory: np.ndarray | None = None  # last contacts, or the angles' slow average
        self._signal = np.zeros((batch, num))
        self._state = state
        if self.form == "contact_reset":
            assert state is not None, "contact_reset acts on the CPGs' state"
            gain = np.broadcast_to(np.asarray(self.gain, dtype=np.float64), (batch, num))
            # (4, batch, num) reset targets: the start, or its swap (u1<->u2, v1<->v2)
            swapped = state[[1, 0, 3, 2]]
            self._target = np.where(gain >= 0, state, swapped)
            self._strength = np.abs(gain)

    @property
    def needs_contacts(self) -> bool:
        return self.form in ("contact", "contact_events", "contact_reset")

    @property
    def needs_angles(self) -> bool:
        return self.form in ("joint_angle", "joint_position")

    def __call__(self, contacts: np.ndarray | None,
                 angles: np.ndarray | None) -> np.ndarray | None:
        """The (2, batch, num) input to add to s1, s2, from this tick's sensors:
        ``contacts`` (batch, num) in {0, 1}, ``angles`` (batch, num) in rad; None for
        ``contact_reset``, which moves the CPGs' state instead."""
        f = self._signal
        if self.form == "contact_reset":
            assert contacts is not None and self._state is not None
            if self._memory is None:
                self._memory = contacts.copy()
            landed = (contacts > self._memory) * self._strength  # 0 where no touch-down
            self._memory[...] = contacts
            if landed.any():
                self._state += landed * (self._target - self._state)
            return None
        if self.form == "contact":
            assert contacts is not None
            np.multiply(contacts, 2.0, out=f)
            f -= 1.0
        elif self.form == "contact_events":
            assert contacts is not None
            if self._memory is None:
                self._memory = contacts.copy()  # the starting pose is not an event
            f *= self._decay
            f += contacts - self._memory
            self._memory[...] = contacts
        elif self.form == "joint_angle":
            assert angles is not None
            if self._memory is None:
                self._memory = angles.copy()
            self._memory += (1.0 - self._decay) * (angles - self._memory)
            np.subtract(angles, self._memory, out=f)
        elif self.form == "joint_position":
            assert angles is not None
            f[...] = angles
        np.multiply(f, self.gain, out=self._out[0])
        np.negative(self._out[0], out=self._out[1])
        return self._out
