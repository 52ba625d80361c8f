"""The Box2D engine: the original program's setup on pybox2d (the ``box2d`` package).

Built exactly as the original did (model.md): the ground edge first, then per segment beam,
right circle, left circle, right hinge, left hinge and the weld to the previous segment
(b2WeldJoint initialised at the circles' midpoint); 8 velocity and 3 position iterations.
Sleeping is allowed, as in the original: a creature that stays still for half a second
falls asleep (its velocities are zeroed) and is woken the next tick, when its motor speeds
are set (b2RevoluteJoint::SetMotorSpeed wakes both bodies). Since we write the speeds
straight into the joints (below), we wake a sleeping creature's bodies ourselves.

Motor speeds are written, and poses read, for the whole batch in one numpy operation on
Box2D's own structs (``_structs``): through pybox2d's bindings the 8 motor speeds of a
4-segment creature alone cost a third of its physics. Box2D works in float32: a speed is
rounded to float32 exactly as ``SetMotorSpeed`` would.
"""

from __future__ import annotations

import time
from typing import Any, TypedDict

import numpy as np
from Box2D import b2

from ..config import WorldConfig
from . import _structs
from .layout import Layout
from .terrain import Terrain


class _Creature:
    """One creature's world, bodies in layout order, hinges in joint order."""

    def __init__(self, layout: Layout, world: WorldConfig) -> None:
        body = layout.body
        w = b2.world(gravity=(0.0, world.gravity), doSleep=True)
        terrain = Terrain.of(world, layout)
        ground = w.CreateStaticBody()
        points = list(zip(terrain.xs.tolist(), terrain.ys.tolist()))
        if terrain.flat:  # the original's one edge
            ground.CreateEdgeFixture(vertices=points, friction=world.ground_friction)
        else:
            ground.CreateFixture(shape=b2.chainShape(vertices_chain=points),
                                 friction=world.ground_friction)
        joints = layout.joint_settings
        self.bodies: list[Any] = []
        hinges: list[Any] = [None] * len(layout.hinges)
        for k in range(body.segments):
            for index in (3 * k, 3 * k + 1, 3 * k + 2):  # beam, right circle, left circle
                part = layout.bodies[index]
                b = w.CreateDynamicBody(position=(part.x, part.y))
                if part.kind == "beam":
                    b.CreatePolygonFixture(box=(body.beam_width / 2, body.beam_height / 2),
                                           density=body.density, friction=part.friction,
                                           restitution=0.0)
                else:
                    b.CreateCircleFixture(radius=body.radius, density=body.density,
                                          friction=part.friction, restitution=0.0)
                self.bodies.append(b)
            for i in (2 * k + 1, 2 * k):  # right hinge, then left
                h = layout.hinges[i]
                hinges[i] = w.CreateRevoluteJoint(
                    bodyA=self.bodies[h.beam], bodyB=self.bodies[h.circle],
                    localAnchorA=h.beam_anchor, localAnchorB=h.circle_anchor,
                    enableMotor=True, maxMotorTorque=joints[i].torque, motorSpeed=0.0,
                    enableLimit=True, lowerAngle=joints[i].lower, upperAngle=joints[i].upper)
            if k > 0:
                weld = layout.welds[k - 1]
                w.CreateWeldJoint(bodyA=self.bodies[weld.a], bodyB=self.bodies[weld.b],
                                  anchor=weld.anchor)
        self.hinges: list[Any] = hinges  # every slot filled, in joint order
        self.world = w


class Box2DCreatures:
    """The ``Creatures`` protocol on Box2D (see the module docstring)."""

    def __init__(self, layout: Layout, world: WorldConfig, count: int) -> None:
        self.layout, self.count = layout, count
        self._step_args = (world.step, world.iterations, world.position_iterations)
        self._creatures = [_Creature(layout, world) for _ in range(count)]
        self._running = [c.world for c in self._creatures]
        self._alive = np.ones(count, dtype=bool)
        self._hinges = [j for c in self._creatures for j in c.hinges]
        self._bodies = [b for c in self._creatures for b in c.bodies]
        offsets = _offsets()
        self._speeds = self._poses = self._flags = None
        if offsets is not None:
            try:
                self._speeds = _structs.StructFields([int(j.this) for j in self._hinges],
                                                     [offsets["motor_speed"]], np.float32)
                self._poses = _structs.StructFields([int(b.this) for b in self._bodies],
                                                    offsets["body"], np.float32)
                # One body per creature: a creature is one island, asleep or awake as one.
                self._flags = _structs.StructFields(
                    [int(c.bodies[0].this) for c in self._creatures], [offsets["flags"]],
                    np.uint16)
            except ValueError:
                self._speeds = self._poses = self._flags = None
        self._state = np.zeros((count, len(layout.bodies), 6))

    def set_rates(self, rates: np.ndarray) -> None:
        if self._speeds is not None and self._flags is not None:
            self._speeds.scatter(0, rates.ravel())
            asleep = (self._flags.gather_field(0) & _AWAKE) == 0
            if asleep.any():
                for k in np.flatnonzero(asleep & self._alive).tolist():
                    for b in self._creatures[k].bodies:
                        b.awake = True
        else:
            for joint, speed in zip(self._hinges, rates.ravel().tolist()):
                joint.motorSpeed = speed

    def step(self) -> None:
        dt, velocity, position = self._step_args
        for w in self._running:
            w.Step(dt, velocity, position)

    def state(self) -> np.ndarray:
        if self._poses is not None:
            flat = self._poses.gather().astype(np.float64)
        else:
            flat = np.array([(b.position.x, b.position.y, b.angle, b.linearVelocity.x,
                              b.linearVelocity.y, b.angularVelocity) for b in self._bodies])
        fresh = flat.reshape(self.count, len(self.layout.bodies), 6)
        self._state[self._alive] = fresh[self._alive]
        return self._state.copy()

    def motor_impulses(self) -> np.ndarray:
        return np.array([j.GetMotorTorque(1.0) for j in self._hinges]).reshape(self.count, -1)

    def retire(self, creature: int) -> None:
        if self._alive[creature]:
            self._alive[creature] = False
            self._running = [c.world for c, alive in zip(self._creatures, self._alive)
                             if alive]


class _Offsets(TypedDict):
    motor_speed: int
    flags: int
    body: list[int]


_FOUND: list[_Offsets | None] = []
_AWAKE = 0x0002  # b2Body::e_awakeFlag


def _offsets() -> _Offsets | None:
    """Where b2RevoluteJoint keeps its motor speed and b2Body its pose and velocity.

    A setter may write several fields (SetTransform also sets the sweep's start), so the
    candidates are told apart on a body that moves: the field that the getter reads."""
    if _FOUND:
        return _FOUND[0]
    w = b2.world(gravity=(0.0, -9.8), doSleep=False)
    a = w.CreateDynamicBody(position=(0.0, 5.0))
    a.CreateCircleFixture(radius=1.0, density=1.0)
    c = w.CreateDynamicBody(position=(2.0, 5.0))
    c.CreateCircleFixture(radius=1.0, density=1.0)
    joint = w.CreateRevoluteJoint(bodyA=a, bodyB=c, localAnchorA=(1.0, 0.0),
                                  localAnchorB=(-1.0, 0.0), enableMotor=True,
                                  maxMotorTorque=10.0)
    f32 = np.float32
    speed = _structs.find_offsets(int(joint.this), lambda v: setattr(joint, "motorSpeed", v), f32)
    addr = int(a.this)
    candidates = [
        _structs.find_offsets(addr, lambda v: setattr(a, "position", (v, 5.0)), f32),
        _structs.find_offsets(addr, lambda v: setattr(a, "position", (0.0, v)), f32),
        _structs.find_offsets(addr, lambda v: setattr(a, "angle", v), f32, (1.25, -2.5)),
        _structs.find_offsets(addr, lambda v: setattr(a, "linearVelocity", (v, 0.5)), f32),
        _structs.find_offsets(addr, lambda v: setattr(a, "linearVelocity", (0.5, v)), f32),
        _structs.find_offsets(addr, lambda v: setattr(a, "angularVelocity", v), f32),
    ]
    a.position, a.angle, a.linearVelocity, a.angularVelocity = (0.0, 5.0), 0.0, (1.0, 2.0), 3.0
    joint.motorSpeed = 4.0
    for _ in range(3):
        w.Step(1 / 60, 8, 3)
    truth = (a.position.x, a.position.y, a.angle, a.linearVelocity.x, a.linearVelocity.y,
             a.angularVelocity)
    chosen = []
    for options, value in zip(candidates, truth):
        match = [off for off in options if _structs.read_field(addr, off, f32) == value]
        chosen.append(match[0] if match else None)
    speed_ok = [off for off in speed if _structs.read_field(int(joint.this), off, f32) == 4.0]
    flags = []
    for off in range(0, 64, 2):
        a.awake = True
        on = _structs.read_field(addr, off, np.uint16)
        a.awake = False
        off_value = _structs.read_field(addr, off, np.uint16)
        if int(on) ^ int(off_value) == _AWAKE and int(on) & _AWAKE:
            flags.append(off)
    a.awake = True
    body = [off for off in chosen if off is not None]
    found: _Offsets | None = None
    if len(body) == len(chosen) and speed_ok and flags:
        found = {"motor_speed": speed_ok[0], "flags": flags[0], "body": body}
    _FOUND.append(found)
    return found


def build(layout: Layout, world: WorldConfig, count: int) -> Box2DCreatures:
    return Box2DCreatures(layout, world, count)


def floor_seconds(layout: Layout, world: WorldConfig, count: int, ticks: int) -> float:
    """Bare ``world.Step`` calls for ``count`` creatures, motor speeds held constant."""
    creatures = [_Creature(layout, world) for _ in range(count)]
    for c in creatures:
        for i, joint in enumerate(c.hinges):
            if joint is not None:
                joint.motorSpeed = 5.0 if i % 2 else -5.0
        for b in c.bodies:  # still at constant speeds, it would sleep and cost nothing
            b.sleepingAllowed = False
    dt, velocity, position = world.step, world.iterations, world.position_iterations
    start = time.perf_counter()
    for c in creatures:
        w = c.world
        for _ in range(ticks):
            w.Step(dt, velocity, position)
    return time.perf_counter() - start
