"""The Creepture's body as the original program built it, engine-neutral (model.md, Body).

Each segment k is three rigid bodies, created in this order: its beam, its right circle, its
left circle. Start positions are the original's, truncated to integers toward zero: beam k at
x_k (x_0 = 0, x_(k+1) = trunc(x_k + pitch)), right circle at trunc(x_k + spacing), left circle
at trunc(x_k - spacing); so each joint starts with a small gap between its two anchors that
the solver pulls shut. Then segment k's right joint (beam -> right circle), left joint
(beam -> left circle) and, for k > 0, the weld that fuses segment k-1's right circle to
segment k's left circle. Joint 2k is segment k's left joint, 2k+1 its right one (CPG i drives
joint i); segment 0 is the tail, the head is the last segment's right circle.

Both engines build exactly this, in this order; the rest of the program reads bodies in
``Layout.bodies`` order (the order of recorded frames).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ..config import BodyConfig
from ..damage import JointSetting, joint_settings


@dataclass(frozen=True)
class Part:
    """One rigid body at rest: a beam (box) or a circle, at (x, y)."""

    kind: str          # "beam" | "circle"
    segment: int
    x: float
    y: float
    friction: float


@dataclass(frozen=True)
class Hinge:
    """A motorised revolute joint: anchors in the beam's and the circle's local frames."""

    beam: int          # index into Layout.bodies
    circle: int
    beam_anchor: tuple[float, float]
    circle_anchor: tuple[float, float]


@dataclass(frozen=True)
class Weld:
    """Two circle bodies fused at a world anchor, at their starting relative angle (0)."""

    a: int
    b: int
    anchor: tuple[float, float]


@dataclass(frozen=True)
class Layout:
    """Bodies, hinges (in CPG order) and welds of one creature, and their creation order."""

    body: BodyConfig
    bodies: tuple[Part, ...]
    hinges: tuple[Hinge, ...]          # index i = joint i = CPG i
    welds: tuple[Weld, ...]            # weld k-1 joins segment k-1 and segment k
    head: int                          # body index of the head circle

    @classmethod
    def of(cls, body: BodyConfig) -> Layout:
        half_arm = body.beam_width / 2 - body.joint_inset
        y = body.radius  # circles touching the ground
        parts: list[Part] = []
        hinges: list[Hinge] = []
        welds: list[Weld] = []
        x = 0
        previous_right = -1
        for k in range(body.segments):
            friction = body.first_beam_friction if k == 0 else body.friction
            beam = len(parts)
            parts.append(Part("beam", k, float(x), y, friction))
            right = len(parts)
            parts.append(Part("circle", k, float(math.trunc(x + body.circle_spacing)), y,
                              body.friction))
            left = len(parts)
            parts.append(Part("circle", k, float(math.trunc(x - body.circle_spacing)), y,
                              body.friction))
            hinges.append(Hinge(beam, left, (-half_arm, 0.0), (body.joint_offset, 0.0)))
            hinges.append(Hinge(beam, right, (half_arm, 0.0), (-body.joint_offset, 0.0)))
            if k > 0:
                welds.append(Weld(previous_right, left, (parts[left].x - body.radius, y)))
            previous_right = right
            x = math.trunc(x + body.pitch)
        return cls(body, tuple(parts), tuple(hinges), tuple(welds), previous_right)

    # --- orders ----------------------------------------------------------------------------
    def creation(self) -> list[tuple[str, int]]:
        """Joints in the order the original created them: per segment right hinge, left
        hinge, weld. Items are ("hinge", joint index) or ("weld", weld index)."""
        out: list[tuple[str, int]] = []
        for k in range(self.body.segments):
            out += [("hinge", 2 * k + 1), ("hinge", 2 * k)]
            if k > 0:
                out.append(("weld", k - 1))
        return out

    def box2d_solve_order(self) -> list[tuple[str, int]]:
        """The order Box2D's island solver visits the joints while no two parts of the
        creature touch: a depth-first walk from the newest body, each body's joints newest
        first (b2World::Solve). The pymunk engine solves in this order too."""
        created = self.creation()
        touching: list[list[int]] = [[] for _ in self.bodies]  # per body, joints, oldest first
        for n, (kind, i) in enumerate(created):
            a, b = self._ends(kind, i)
            touching[a].append(n)
            touching[b].append(n)
        seen_body = [False] * len(self.bodies)
        seen_joint = [False] * len(created)
        order: list[tuple[str, int]] = []
        for seed in reversed(range(len(self.bodies))):  # Box2D's body list: newest first
            if seen_body[seed]:
                continue
            stack, seen_body[seed] = [seed], True
            while stack:
                body = stack.pop()
                for n in reversed(touching[body]):
                    if seen_joint[n]:
                        continue
                    seen_joint[n] = True
                    order.append(created[n])
                    a, b = self._ends(*created[n])
                    other = b if a == body else a
                    if not seen_body[other]:
                        seen_body[other] = True
                        stack.append(other)
        return order

    def _ends(self, kind: str, i: int) -> tuple[int, int]:
        if kind == "hinge":
            return self.hinges[i].beam, self.hinges[i].circle
        return self.welds[i].a, self.welds[i].b

    # --- derived arrays -----------------------------------------------------------------------
    @cached_property
    def joint_settings(self) -> list[JointSetting]:
        """Each joint's motor torque and limits, ``body.damage`` applied (damage.py)."""
        b = self.body
        return joint_settings(b.damage, b.segments, b.motor_torque, b.joint_limit)

    @cached_property
    def beams(self) -> np.ndarray:
        return np.array([i for i, p in enumerate(self.bodies) if p.kind == "beam"])

    @cached_property
    def circles(self) -> np.ndarray:
        """Circle bodies, tail to head (left then right circle of each segment)."""
        return np.array([h.circle for h in self.hinges])

    @cached_property
    def masses(self) -> np.ndarray:
        b = self.body
        beam = b.density * b.beam_width * b.beam_height
        circle = b.density * math.pi * b.radius ** 2
        return np.array([beam if p.kind == "beam" else circle for p in self.bodies])

    @cached_property
    def hinge_beams(self) -> np.ndarray:
        return np.array([h.beam for h in self.hinges])

    @cached_property
    def hinge_circles(self) -> np.ndarray:
        """Per joint i, the body of the circle it drives (its foot, for contacts)."""
        return np.array([h.circle for h in self.hinges])
