"""Box2D's joint position solver, vectorised over a batch of creatures.

The original's start positions leave gaps of 0.25 to 1.25 between each joint's two anchors.
Box2D closes them in its position phase: after each step, a few Gauss-Seidel passes of
Newton steps over the joints move the bodies, without touching their velocities
(b2RevoluteJoint / b2WeldJoint ``SolvePositionConstraints``). pymunk instead closes joint
gaps through velocity, against friction, so a creature's first second would already differ.
The pymunk engine therefore runs this solver after each of its first steps, with pymunk's
own joint correction off, then hands over to pymunk.

Each pass follows Box2D: joints in its solve order; per joint the point error C, the effective
mass K, the impulse -K^-1 C (a weld also solves its angle); a creature stops early once every
joint is within Box2D's slops. Bodies' local centres are their origins.
"""

from __future__ import annotations

import math

import numpy as np

from ..numerics import Numerics
from .layout import Layout

LINEAR_SLOP = 0.005                  # b2_linearSlop
ANGULAR_SLOP = 2.0 / 180.0 * math.pi  # b2_angularSlop


class JointSolver:
    """The joints of a layout, with each body's inverse mass and inertia."""

    def __init__(self, layout: Layout, inv_mass: np.ndarray, inv_inertia: np.ndarray,
                 iterations: int, numerics: Numerics) -> None:
        self.iterations = iterations
        self.numerics = numerics
        self.inv_mass, self.inv_inertia = inv_mass, inv_inertia
        self.joints: list[tuple[bool, int, int, tuple[float, float], tuple[float, float]]] = []
        for kind, i in layout.box2d_solve_order():
            if kind == "hinge":
                h = layout.hinges[i]
                self.joints.append((False, h.beam, h.circle, h.beam_anchor, h.circle_anchor))
            else:
                w = layout.welds[i]
                a, b = layout.bodies[w.a], layout.bodies[w.b]
                self.joints.append((True, w.a, w.b, (w.anchor[0] - a.x, w.anchor[1] - a.y),
                                    (w.anchor[0] - b.x, w.anchor[1] - b.y)))

    def solve(self, x: np.ndarray, y: np.ndarray, angle: np.ndarray) -> None:
        """Move (x, y, angle), each (bodies, creatures), in place. A creature that has
        converged gets zero impulses from then on, so it stays exactly where it is."""
        active = np.ones(x.shape[1])
        for _ in range(self.iterations):
            ok = np.ones(x.shape[1], dtype=bool)
            for weld, a, b, la, lb in self.joints:
                ok &= self._joint(active, weld, a, b, la, lb, x, y, angle)
            active[ok] = 0.0
            if not active.any():
                return

    def _rotations(self, aa: np.ndarray, ab: np.ndarray
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """cos and sin of both bodies' angles (portable: in one call, for its cost)."""
        if self.numerics.name == "native":
            return np.cos(aa), np.sin(aa), np.cos(ab), np.sin(ab)
        s, c = self.numerics.sincos(np.stack([aa, ab]))
        return c[0], s[0], c[1], s[1]

    def _joint(self, active: np.ndarray, weld: bool, a: int, b: int, la: tuple[float, float],
               lb: tuple[float, float], x: np.ndarray, y: np.ndarray, angle: np.ndarray
               ) -> np.ndarray:
        ma, mb = self.inv_mass[a], self.inv_mass[b]
        ia, ib = self.inv_inertia[a], self.inv_inertia[b]
        xa, ya, aa, xb, yb, ab = x[a], y[a], angle[a], x[b], y[b], angle[b]
        ca, sa, cb, sb = self._rotations(aa, ab)
        rax, ray = ca * la[0] - sa * la[1], sa * la[0] + ca * la[1]
        rbx, rby = cb * lb[0] - sb * lb[1], sb * lb[0] + cb * lb[1]
        cx, cy = xb + rbx - xa - rax, yb + rby - ya - ray
        ok = self.numerics.hypot(cx, cy) <= LINEAR_SLOP
        k11 = ma + mb + ia * ray * ray + ib * rby * rby
        k12 = -ia * rax * ray - ib * rbx * rby
        k22 = ma + mb + ia * rax * rax + ib * rbx * rbx
        if not weld:
            inv = -active / (k11 * k22 - k12 * k12)   # K is never singular here
            px = inv * (k22 * cx - k12 * cy)
            py = inv * (k11 * cy - k12 * cx)
            turn_a = ia * (rax * py - ray * px)
            turn_b = ib * (rbx * py - rby * px)
        else:
            cz = ab - aa
            ok &= np.abs(cz) <= ANGULAR_SLOP
            k13 = -ray * ia - rby * ib
            k23 = rax * ia + rbx * ib
            k33 = ia + ib
            # b2Mat33::Solve33 by Cramer's rule: columns ex, ey, ez of the symmetric K.
            cof1 = k22 * k33 - k23 * k23
            cof2 = k23 * k13 - k12 * k33
            cof3 = k12 * k23 - k22 * k13
            inv = -active / (k11 * cof1 + k12 * cof2 + k13 * cof3)
            px = inv * (cx * cof1 + cy * cof2 + cz * cof3)
            py = inv * (k11 * (cy * k33 - k23 * cz) + k12 * (k13 * cz - cx * k33)
                        + k13 * (cx * k23 - cy * k13))
            pz = inv * (k11 * (k22 * cz - k23 * cy) + k12 * (k23 * cx - k12 * cz)
                        + k13 * (k12 * cy - k22 * cx))
            turn_a = ia * (rax * py - ray * px + pz)
            turn_b = ib * (rbx * py - rby * px + pz)
        x[a] = xa - ma * px
        y[a] = ya - ma * py
        angle[a] = aa - turn_a
        x[b] = xb + mb * px
        y[b] = yb + mb * py
        angle[b] = ab + turn_b
        return np.asarray(ok)
