"""Simulate a batch of creatures: the CPG batch drives each creature's motors, tick by tick.

The hot loop is one vectorised CPG tick for the whole batch, then per creature the motor rates
and one physics step, called straight through pymunk's cffi layer (its Python wrappers cost
more than the physics at this size). Nothing of one creature touches another: each has its own
space, so a result is the same whatever batch, position or process computed it.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from pymunk._chipmunk import lib

from .body import Creature, build_creature
from .config import LabConfig
from .cpg import CPGBatch
from .fitness import INVALID_FITNESS, fitness_value, worst_window_fitness
from .errors import GenomeError
from .genome import Genome
from .motors import MotorRates

CHECK_EVERY = 30          # ticks between blow-up checks (0.5 s)
MAX_SPEED = 1000.0        # units/s; no real gait comes near it
MAX_HEIGHT = 1000.0
CONTACT_MARGIN = 0.15     # a circle this close to the ground touches it (pymunk's slop is 0.1)


@dataclass
class Evaluation:
    """The outcome of one creature's simulation."""

    fitness: float
    distance: float                   # over the fitness window, +x is forward
    energy: float                     # over the fitness window, in the configured measure
    valid: bool = True
    reason: str = ""                  # why not valid
    distances: dict[float, float] = field(default_factory=dict)  # at requested times (s)
    frames: np.ndarray | None = None  # (ticks + 1, bodies, 3): x, y, angle, if recorded
    outputs: np.ndarray | None = None  # (ticks, num): Output_i, if recorded


def ticks_for(seconds: float, step: float) -> int:
    return max(1, round(seconds / step))


class _Probe:
    """Reads one creature's state through cffi: the distance measure and blow-up checks."""

    def __init__(self, creature: Creature, measure: str) -> None:
        self.bodies = [b._body for b in creature.bodies]  # noqa: SLF001
        masses = [b.mass for b in creature.bodies]
        self.weights = [m / sum(masses) for m in masses]
        self.head = creature.head._body  # noqa: SLF001
        self.measure = measure
        self.joint_circles = [(b._body, off[0]) for b, off in creature.joint_circles]  # noqa: SLF001
        self.x0 = self.x()

    def x(self) -> float:
        if self.measure == "head":
            return lib.cpBodyGetPosition(self.head).x
        return sum(w * lib.cpBodyGetPosition(b).x for w, b in zip(self.weights, self.bodies))

    def broken(self) -> str:
        """Why this creature's physics is not believable any more, or ''."""
        for b in self.bodies:
            p, v = lib.cpBodyGetPosition(b), lib.cpBodyGetVelocity(b)
            values = (p.x, p.y, v.x, v.y, lib.cpBodyGetAngle(b))
            if not all(map(math.isfinite, values)):
                return "non-finite state"
            if math.hypot(v.x, v.y) > MAX_SPEED:
                return "absurd speed"
            if p.y < 0.0:
                return "sank through the ground"
            if p.y > MAX_HEIGHT:
                return "flew off"
        return ""

    def contacts(self, radius: float) -> list[float]:
        """1.0 for each joint whose circle touches the ground (within CONTACT_MARGIN)."""
        out = []
        for body, offset in self.joint_circles:
            p, a = lib.cpBodyGetPosition(body), lib.cpBodyGetAngle(body)
            out.append(1.0 if p.y + offset * math.sin(a) - radius < CONTACT_MARGIN else 0.0)
        return out

    def frame(self) -> list[tuple[float, float, float]]:
        out = []
        for b in self.bodies:
            p = lib.cpBodyGetPosition(b)
            out.append((p.x, p.y, lib.cpBodyGetAngle(b)))
        return out


def simulate(genomes: Sequence[Genome], config: LabConfig, times: Sequence[float] = (),
             record: bool = False) -> list[Evaluation]:
    """Evaluate ``genomes`` under ``config``: fitness over the fitness window, plus the
    distance at each of ``times`` (s), and optionally every body's pose and CPG output."""
    if not genomes:
        return []
    for g in genomes:
        if g.num != config.num:
            raise GenomeError(f"genome has {g.segments} segments but the config has "
                              f"{config.body.segments}")
    body, fit = config.body, config.fitness
    dt = body.step
    fit_ticks = config.fitness_ticks
    time_ticks = {t: ticks_for(t, dt) for t in times}
    window_ticks = [round(k * fit_ticks / fit.windows) for k in range(1, fit.windows + 1)]
    total = max([fit_ticks, *time_ticks.values()])
    stops = sorted({fit_ticks, *time_ticks.values(), *window_ticks})
    checks = set(range(CHECK_EVERY, total + 1, CHECK_EVERY)) | set(stops)
    mechanical = fit.energy == "mechanical"

    creatures = [build_creature(body) for _ in genomes]
    probes = [_Probe(c, fit.distance) for c in creatures]
    cpg = CPGBatch(np.stack([g.weights for g in genomes]),
                   np.stack([g.initial_state for g in genomes]), config.cpg, dt)
    n = len(genomes)
    drive_sum = np.zeros((n, config.num))
    mech_sum = [0.0] * n
    at_tick: list[dict[int, float]] = [{} for _ in range(n)]      # distance at stop ticks
    energy_at: list[dict[int, float]] = [{} for _ in range(n)]    # energy at stop ticks
    broken = [""] * n
    broken_at = [total + 1] * n
    frames = [[p.frame()] for p in probes] if record else None
    outputs = np.empty((total, n, config.num)) if record else None

    space_step = lib.cpSpaceStep
    motor_rates = MotorRates([m for c in creatures for m in c.motors])
    get_impulse, get_spin = lib.cpConstraintGetImpulse, lib.cpBodyGetAngularVelocity
    joints = [[(m._constraint, m.a._body, m.b._body) for m in c.motors]  # noqa: SLF001
              for c in creatures]
    running = [(b, c.space._space) for b, c in enumerate(creatures)]  # noqa: SLF001
    feedback = None
    contact_gain = config.cpg.feedback_gain if config.cpg.feedback == "contact" else None
    if contact_gain is not None:
        feedback = np.zeros((2, n, config.num))
        contact = np.array([p.contacts(body.radius) for p in probes])
    for tick in range(1, total + 1):
        if feedback is not None:
            # Contact excites the extensor and inhibits the flexor: k * (2c - 1), +/-.
            np.multiply(contact, 2.0 * contact_gain, out=feedback[0])
            feedback[0] -= contact_gain
            np.negative(feedback[0], out=feedback[1])
        output, drive = cpg.step(feedback)
        if tick <= fit_ticks:
            drive_sum += drive
        if outputs is not None:
            outputs[tick - 1] = output
        motor_rates.set(output)
        for _, space in running:
            space_step(space, dt)
        if mechanical and tick <= fit_ticks:
            for b, _ in running:
                mech_sum[b] += sum(abs(get_impulse(m) * (get_spin(a) - get_spin(c)))
                                   for m, a, c in joints[b])
        if frames is not None:
            for b, _ in running:
                frames[b].append(probes[b].frame())
        if feedback is not None:
            for b, _ in running:
                contact[b] = probes[b].contacts(body.radius)
        if tick in checks:
            for b, _ in running:
                why = probes[b].broken()
                if why:
                    broken[b], broken_at[b] = why, tick
                elif tick in stops:
                    at_tick[b][tick] = probes[b].x() - probes[b].x0
                    energy_at[b][tick] = mech_sum[b] if mechanical else \
                        sum(drive_sum[b].tolist())
            if any(broken[b] for b, _ in running):
                running = [r for r in running if not broken[r[0]]]

    results = []
    for b in range(n):
        energy = mech_sum[b] if mechanical else sum(drive_sum[b].tolist())
        valid = broken_at[b] > fit_ticks
        distance = at_tick[b].get(fit_ticks, math.nan)
        if not valid:
            fitness = INVALID_FITNESS
        elif fit.windows == 1:
            fitness = fitness_value(distance, energy, fit.gamma, config.num)
        else:
            fitness = worst_window_fitness([at_tick[b][k] for k in window_ticks],
                                           [energy_at[b][k] for k in window_ticks],
                                           fit.gamma, config.num)
        res = Evaluation(
            fitness=fitness,
            distance=distance, energy=energy, valid=valid,
            reason=broken[b],
            distances={t: at_tick[b].get(k, math.nan) for t, k in time_ticks.items()},
        )
        if record:
            last = min(broken_at[b], total + 1)
            res.frames = np.asarray(frames[b][:last], dtype=np.float64)
            res.outputs = outputs[:, b].copy()
        results.append(res)
    return results
