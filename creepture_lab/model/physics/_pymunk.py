"""The pymunk engine: the original's body in chipmunk, calibrated to track Box2D.

What makes pymunk behave like the original's Box2D (each measured on box2d-reference.json,
see docs/notebook.md):

- Constraints are added in the order Box2D's island solver visits them, and within a hinge
  motor, limit, point (b2RevoluteJoint's order). A weld is a pivot plus a gear joint.
- The starting gaps are closed Box2D's way: for the first ``SETTLE_STEPS`` steps pymunk's own
  joint correction is off and Box2D's position solver (``_settle``) runs after each step.
- Box2D's contact geometry: a 0.01 skin on the beams and the ground (b2_polygonRadius) and an
  allowed overlap of 0.005 (b2_linearSlop), so a circle rests at the same height.
- Friction: Box2D mixes sqrt(f1 * f2), chipmunk f1 * f2, so each shape gets sqrt(f).
- Masses and inertias are Box2D's (the box without its skin), set on the bodies.

Each creature lives in its own space, and its shapes get hash ids that depend only on their
order, so the contact solver sees the same thing in any process or batch.
"""

from __future__ import annotations

import functools
import itertools
import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pymunk
from pymunk._chipmunk import ffi, lib

from ..config import WorldConfig
from ..numerics import of as numerics_of
from . import _structs
from ._settle import JointSolver
from .layout import Layout
from .terrain import Terrain

SKIN = 0.01             # b2_polygonRadius
SLOP = 0.005            # b2_linearSlop
SETTLE_STEPS = 30       # steps (the pre-step included) with Box2D's joint position passes


def mass_properties(layout: Layout) -> tuple[np.ndarray, np.ndarray]:
    """Box2D's mass and rotational inertia of each body (about its centre)."""
    b = layout.body
    mass = layout.masses
    inertia = np.array([m * (b.beam_width ** 2 + b.beam_height ** 2) / 12 if p.kind == "beam"
                        else m * b.radius ** 2 / 2 for m, p in zip(mass, layout.bodies)])
    return mass, inertia


@dataclass(frozen=True)
class _Plan:
    """What every creature of a batch shares: the ground's points, the bodies' masses and
    inertias, and the order in which Box2D's island solver visits the joints."""

    ground: list[tuple[float, float]]
    mass: list[float]
    inertia: list[float]
    order: list[tuple[str, int]]

    @classmethod
    def of(cls, layout: Layout, world: WorldConfig) -> _Plan:
        ground = Terrain.of(world, layout)
        mass, inertia = mass_properties(layout)
        return cls(list(zip(ground.xs.tolist(), ground.ys.tolist())), mass.tolist(),
                   inertia.tolist(), list(layout.box2d_solve_order()))


def _ground(static: object, points: list[tuple[float, float]], world: WorldConfig
            ) -> list[object]:
    """The ground's edges on the static body."""
    shapes: list[object] = []
    for k, (start, end) in enumerate(itertools.pairwise(points)):
        edge = lib.cpSegmentShapeNew(static, start, end, SKIN)
        lib.cpShapeSetFriction(edge, math.sqrt(world.ground_friction))
        if len(points) > 2:  # no bumps where two edges meet
            lib.cpSegmentShapeSetNeighbors(edge, points[max(k - 1, 0)],
                                           points[min(k + 2, len(points) - 1)])
        shapes.append(edge)
    return shapes


class _Creature:
    """One creature's space, bodies (layout order), motors (joint order), settle joints.

    Built with chipmunk's own calls, the very ones pymunk's classes make, in the same order
    (so the same bits), without pymunk's Python objects: those cost about 1 ms a creature
    in attribute checks, weak references and handles, and nothing here reads them. The
    pointers are freed together, space first (see ``_free``)."""

    def __init__(self, layout: Layout, world: WorldConfig, plan: _Plan) -> None:
        space = lib.cpSpaceNew()
        lib.cpSpaceSetGravity(space, (0.0, world.gravity))
        lib.cpSpaceSetIterations(space, world.iterations)
        lib.cpSpaceSetCollisionSlop(space, SLOP)
        static = lib.cpBodyNewStatic()  # pymunk's space.static_body
        lib.cpSpaceAddBody(space, static)
        # made in the order pymunk's classes make them: the ground, the bodies, the joints
        shapes = [*_ground(static, plan.ground, world), *self._bodies(layout, plan)]
        constraints = self._joints(layout, plan)
        for index, s in enumerate(shapes):
            lib.cpShapeSetHashID(s, index)
        # pymunk's space.add: the bodies, then the shapes and constraints in turn
        for b in self.bodies:
            lib.cpSpaceAddBody(space, b)
        for s in shapes:
            lib.cpSpaceAddShape(space, s)
        for c in constraints:
            lib.cpSpaceAddConstraint(space, c)
        self.pointer = ffi.gc(space, functools.partial(
            _free, shapes=shapes, constraints=constraints, bodies=[static, *self.bodies]))

    def _bodies(self, layout: Layout, plan: _Plan) -> list[object]:
        """The beams and circles (``self.bodies``); returns their shapes."""
        body = layout.body
        shapes: list[object] = []
        self.bodies: list[object] = []
        for part, m, i in zip(layout.bodies, plan.mass, plan.inertia):
            b = lib.cpBodyNew(m, i)
            lib.cpBodySetPosition(b, (part.x, part.y))
            if part.kind == "beam":
                shape = lib.cpBoxShapeNew(b, body.beam_width, body.beam_height, SKIN)
            else:
                shape = lib.cpCircleShapeNew(b, body.radius, (0.0, 0.0))
            lib.cpShapeSetFriction(shape, math.sqrt(part.friction))
            lib.cpShapeSetElasticity(shape, 0.0)
            shapes.append(shape)
            self.bodies.append(b)
        return shapes

    def _joints(self, layout: Layout, plan: _Plan) -> list[object]:
        """Each hinge's motor, limit and pivot, and each weld's pivot and gear, in the
        layout's order (``self.motors``, and ``self.settled``: the corrections that are off
        while settling); returns the constraints."""
        joints = layout.joint_settings
        self.motors: list[object | None] = [None] * len(layout.hinges)
        self.settled: list[object] = []
        constraints: list[object] = []
        for kind, i in plan.order:
            if kind == "hinge":
                h = layout.hinges[i]
                beam, circle = self.bodies[h.beam], self.bodies[h.circle]
                # SimpleMotor(a, b, rate) drives spin(b) - spin(a) to -rate: with a = circle,
                # b = beam, a positive rate turns the circle counter-clockwise (paper's sign).
                motor = lib.cpSimpleMotorNew(circle, beam, 0.0)
                j = joints[i]
                lib.cpConstraintSetMaxForce(motor, j.torque)
                pivot = lib.cpPivotJointNew2(beam, circle, h.beam_anchor, h.circle_anchor)
                group: tuple[object, ...] = (
                    motor, lib.cpRotaryLimitJointNew(beam, circle, j.lower, j.upper), pivot)
                self.motors[i] = motor
                self.settled.append(pivot)
            else:
                w = layout.welds[i]
                a, b = self.bodies[w.a], self.bodies[w.b]
                pivot = lib.cpPivotJointNew2(a, b, lib.cpBodyWorldToLocal(a, w.anchor),
                                             lib.cpBodyWorldToLocal(b, w.anchor))
                gear = lib.cpGearJointNew(a, b, 0.0, 1.0)
                group = (pivot, gear)
                self.settled += [pivot, gear]
            for c in group:
                lib.cpConstraintSetCollideBodies(c, False)
                constraints.append(c)
        for c in self.settled:
            lib.cpConstraintSetMaxBias(c, 0.0)
        return constraints

    def end_settling(self) -> None:
        for c in self.settled:
            lib.cpConstraintSetMaxBias(c, math.inf)


def _free(space: object, shapes: list[object], constraints: list[object],
          bodies: list[object]) -> None:
    """Free a creature: out of the space, the space (which still touches its bodies), then
    each shape, constraint and body."""
    for s in shapes:
        lib.cpSpaceRemoveShape(space, s)
    for c in constraints:
        lib.cpSpaceRemoveConstraint(space, c)
    for b in bodies:
        lib.cpSpaceRemoveBody(space, b)
    lib.cpSpaceFree(space)
    for s in shapes:
        lib.cpShapeFree(s)
    for c in constraints:
        lib.cpConstraintFree(c)
    for b in bodies:
        lib.cpBodyFree(b)


class PymunkCreatures:
    """The ``Creatures`` protocol on pymunk (see the module docstring)."""

    def __init__(self, layout: Layout, world: WorldConfig, count: int) -> None:
        self.layout, self.count = layout, count
        self._dt = world.step
        plan = _Plan.of(layout, world)
        self._creatures = [_Creature(layout, world, plan) for _ in range(count)]
        self._running = [c.pointer for c in self._creatures]
        self._alive = np.ones(count, dtype=bool)
        self._steps = 0
        self.settle_seconds = 0.0  # spent in _settle (bench's breakdown)
        mass, inertia = mass_properties(layout)
        self._solver = JointSolver(layout, 1.0 / mass, 1.0 / inertia, world.position_iterations,
                                   numerics_of(world.numerics))
        self._motor_ptrs = [m for c in self._creatures for m in c.motors if m is not None]
        self._body_ptrs = [b for c in self._creatures for b in c.bodies]
        self._rates = _fields(self._motor_ptrs, _rate_offsets())
        self._poses = _fields(self._body_ptrs, _body_offsets())
        self._moves = _fields(self._body_ptrs, _translation_offsets())
        self._state = np.zeros((count, len(layout.bodies), 6))
        if self._rates is not None:
            self._check_rates()
        if self._poses is not None and not np.array_equal(self._poses.gather(),
                                                          self._read_slow()):
            self._poses = None

    # --- the protocol -------------------------------------------------------------------
    def set_rates(self, rates: np.ndarray) -> None:
        if self._rates is not None:
            self._rates.scatter(0, rates.ravel())
        else:
            self._set_rates_slow(rates.ravel())

    def step(self) -> None:
        step, dt = lib.cpSpaceStep, self._dt
        for space in self._running:
            step(space, dt)
        self._steps += 1
        if self._steps <= SETTLE_STEPS:
            start = time.perf_counter()
            self._settle()
            self.settle_seconds += time.perf_counter() - start
            if self._steps == SETTLE_STEPS:
                for c in self._creatures:
                    c.end_settling()

    def state(self) -> np.ndarray:
        flat = self._poses.gather() if self._poses is not None else self._read_slow()
        fresh = flat.reshape(self.count, len(self.layout.bodies), 6)
        self._state[self._alive] = fresh[self._alive]
        return self._state.copy()

    def motor_impulses(self) -> np.ndarray:
        get = lib.cpConstraintGetImpulse
        return np.array([get(p) for p in self._motor_ptrs]).reshape(self.count, -1)

    def retire(self, creature: int) -> None:
        if self._alive[creature]:
            self._alive[creature] = False
            self._running = [c.pointer for c, alive in zip(self._creatures, self._alive)
                             if alive]

    # --- helpers ------------------------------------------------------------------------
    def _settle(self) -> None:
        rows = np.flatnonzero(self._alive)
        if rows.size == 0:
            return
        s = self.state()[rows].transpose(2, 1, 0)  # (fields, bodies, creatures)
        x, y, a = s[0].copy(), s[1].copy(), s[2].copy()
        self._solver.solve(x, y, a)
        moved = np.stack([x.T, y.T, a.T], axis=-1)  # (creatures, bodies, 3)
        n = len(self.layout.bodies)
        if self._poses is not None and self._moves is not None:
            # Straight into cpBody's p, a and its transform's translation: what
            # cpBodySetPosition / SetAngle store (the centre of gravity is the body's
            # origin, so the translation is p). The transform's rotation is left to
            # cpSpaceStep, which recomputes it from a before anything reads it.
            cells = self._poses.index.reshape(self.count, n, 6)[rows][:, :, :3]
            self._poses.view[cells] = moved
            shift = self._moves.index.reshape(self.count, n, 2)[rows]
            self._moves.view[shift] = moved[:, :, :2]
            return
        set_position, set_angle = lib.cpBodySetPosition, lib.cpBodySetAngle
        for r, row in enumerate(rows.tolist()):
            for k, ptr in enumerate(self._body_ptrs[row * n:(row + 1) * n]):
                set_position(ptr, (float(moved[r, k, 0]), float(moved[r, k, 1])))
                set_angle(ptr, float(moved[r, k, 2]))

    def _read_slow(self) -> np.ndarray:
        out = np.empty((len(self._body_ptrs), 6))
        for k, b in enumerate(self._body_ptrs):
            p, v = lib.cpBodyGetPosition(b), lib.cpBodyGetVelocity(b)
            out[k] = (p.x, p.y, lib.cpBodyGetAngle(b), v.x, v.y, lib.cpBodyGetAngularVelocity(b))
        return out

    def _set_rates_slow(self, rates: np.ndarray) -> None:
        for ptr, rate in zip(self._motor_ptrs, rates.tolist()):
            lib.cpSimpleMotorSetRate(ptr, rate)

    def _check_rates(self) -> None:
        probe = np.linspace(-3.0, 3.0, len(self._motor_ptrs))
        self.set_rates(probe)
        if [lib.cpSimpleMotorGetRate(p) for p in self._motor_ptrs] != probe.tolist():
            self._rates = None
        self.set_rates(np.zeros(len(self._motor_ptrs)))


def _fields(pointers: list[object], offsets: list[int] | None) -> _structs.StructFields | None:
    if offsets is None or not pointers:
        return None
    try:
        return _structs.StructFields([int(ffi.cast("uintptr_t", p)) for p in pointers],
                                     offsets, np.float64)
    except ValueError:
        return None


_OFFSETS: dict[str, list[int] | None] = {}


def _rate_offsets() -> list[int] | None:
    if "rate" not in _OFFSETS:
        a, b = pymunk.Body(1, 1), pymunk.Body(1, 1)
        motor = pymunk.SimpleMotor(a, b, 0.0)
        ptr = motor._constraint
        found = _structs.find_offsets(int(ffi.cast("uintptr_t", ptr)),
                                      lambda v: lib.cpSimpleMotorSetRate(ptr, v), np.float64)
        _OFFSETS["rate"] = found[:1] or None
    return _OFFSETS["rate"]


def _body_offsets() -> list[int] | None:
    """Offsets of p.x, p.y, a, v.x, v.y, w in chipmunk's cpBody."""
    if "body" not in _OFFSETS:
        body = pymunk.Body(1, 1)
        ptr = body._body
        addr = int(ffi.cast("uintptr_t", ptr))
        setters: list[Callable[[float], None]] = [
            lambda v: lib.cpBodySetPosition(ptr, (v, 0.5)),
            lambda v: lib.cpBodySetPosition(ptr, (0.5, v)),
            lambda v: lib.cpBodySetAngle(ptr, v),
            lambda v: lib.cpBodySetVelocity(ptr, (v, 0.5)),
            lambda v: lib.cpBodySetVelocity(ptr, (0.5, v)),
            lambda v: lib.cpBodySetAngularVelocity(ptr, v),
        ]
        # The first match is the field itself (cpBody keeps p and a before its transform);
        # a position's second is its transform's translation (tx, ty).
        found = [_structs.find_offsets(addr, s, np.float64) for s in setters]
        _OFFSETS["body"] = [f[0] for f in found] if all(found) else None
        moves = found[0][1:2] + found[1][1:2]
        _OFFSETS["translation"] = moves if _OFFSETS["body"] and len(moves) == 2 else None
    return _OFFSETS["body"]


def _translation_offsets() -> list[int] | None:
    """Offsets of cpBody's transform.tx and .ty (where cpBodyGetPosition reads)."""
    _body_offsets()
    return _OFFSETS["translation"]


def build(layout: Layout, world: WorldConfig, count: int) -> PymunkCreatures:
    return PymunkCreatures(layout, world, count)


def floor_seconds(layout: Layout, world: WorldConfig, count: int, ticks: int) -> float:
    """Bare ``cpSpaceStep`` calls for ``count`` creatures, motor rates held constant."""
    plan = _Plan.of(layout, world)
    creatures = [_Creature(layout, world, plan) for _ in range(count)]
    for c in creatures:
        c.end_settling()
        for i, motor in enumerate(c.motors):
            if motor is not None:
                lib.cpSimpleMotorSetRate(motor, 5.0 if i % 2 else -5.0)
    step, dt = lib.cpSpaceStep, world.step
    start = time.perf_counter()
    for c in creatures:
        space = c.pointer
        for _ in range(ticks):
            step(space, dt)
    return time.perf_counter() - start
