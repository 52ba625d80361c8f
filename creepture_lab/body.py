"""The Creepture's body in pymunk (paper 2.2, Figure 2; geometry from model.md).

A segment is a beam (box) with a circle at each end, each circle on a motorised revolute joint
with +-limit. Consecutive segments are fused: segment k's right circle and segment k+1's left
circle are one body carrying two touching circle shapes. Segment 0 is the tail (left), the last
segment the head (right); joint 2k is segment k's left joint, 2k+1 its right joint.

Each creature lives alone in its own space at the origin, and its shapes get hash ids that
depend only on their order, so the contact solver sees the same thing in any process.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import pymunk

from .config import BodyConfig


@dataclass
class Creature:
    """A built creature: its space, bodies in a fixed order, and one motor per joint."""

    space: pymunk.Space
    beams: list[pymunk.Body]      # one per segment, tail first
    circles: list[pymunk.Body]    # segments + 1: tail circle, fused pairs, head circle
    motors: list[pymunk.SimpleMotor]  # joint order: 2k left, 2k+1 right of segment k
    joint_circles: list[tuple[pymunk.Body, tuple[float, float]]]  # per joint: body, offset

    @property
    def bodies(self) -> list[pymunk.Body]:
        """Beams then circle bodies: the order of recorded frames."""
        return self.beams + self.circles

    @property
    def head(self) -> pymunk.Body:
        return self.circles[-1]


def geometry(body: BodyConfig) -> tuple[float, float, float]:
    """(d, pitch, arm): circle centre to beam centre, beam to beam, joint to beam centre."""
    arm = body.beam_width / 2 - body.joint_inset
    d = arm + body.joint_offset
    return d, 2 * d + 2 * body.radius, arm


def build_creature(body: BodyConfig) -> Creature:
    """Build the creature at rest, beams and circle centres at height R, first beam at x = 0."""
    space = pymunk.Space()
    space.gravity = (0.0, body.gravity)
    space.iterations = body.iterations
    d, pitch, arm = geometry(body)
    y0 = body.radius
    shapes: list[pymunk.Shape] = []

    def material(shape: pymunk.Shape) -> pymunk.Shape:
        shape.friction = body.friction
        shape.elasticity = 0.0
        shapes.append(shape)
        return shape

    half = body.ground_half_length
    material(pymunk.Poly(space.static_body, [(-half, -10.0), (half, -10.0), (half, 0.0),
                                               (-half, 0.0)]))
    beams, circles = [], []
    for k in range(body.segments):
        beam = pymunk.Body()
        beam.position = (k * pitch, y0)
        box = material(pymunk.Poly.create_box(beam, (body.beam_width, body.beam_height)))
        box.density = body.density
        beams.append(beam)
    offsets: list[list[tuple[float, float]]] = []
    for c in range(body.segments + 1):
        circle = pymunk.Body()
        if c == 0:
            centres = [-d]
        elif c == body.segments:
            centres = [(c - 1) * pitch + d]
        else:
            centres = [(c - 1) * pitch + d, c * pitch - d]
        x = sum(centres) / len(centres)
        circle.position = (x, y0)
        offsets.append([(cx - x, 0.0) for cx in centres])
        for off in offsets[-1]:
            shape = material(pymunk.Circle(circle, body.radius, off))
            shape.density = body.density
        circles.append(circle)

    motors, constraints, joint_circles = [], [], []
    limit = math.radians(body.joint_limit)
    for i in range(2 * body.segments):
        k, right = divmod(i, 2)
        beam = beams[k]
        circle = circles[k + right]
        offset = offsets[k + right][0 if right else -1]
        pivot_at = (beam.position.x + (arm if right else -arm), y0)
        # SimpleMotor(a, b, rate) drives spin(b) - spin(a) to -rate: with a = circle, b = beam,
        # a positive rate turns the circle counter-clockwise relative to the beam (paper's sign).
        motor = pymunk.SimpleMotor(circle, beam, 0.0)
        motor.max_force = body.motor_torque
        for c in (pymunk.PivotJoint(beam, circle, pivot_at), motor,
                  pymunk.RotaryLimitJoint(beam, circle, -limit, limit)):
            c.collide_bodies = False
            constraints.append(c)
        motors.append(motor)
        joint_circles.append((circle, offset))

    for index, shape in enumerate(shapes):
        shape._hashid = index  # noqa: SLF001 - deterministic ids: see the module docstring
    space.add(*beams, *circles, *shapes, *constraints)
    return Creature(space, beams, circles, motors, joint_circles)
