"""Simulate a batch of creatures: the CPG batch drives each creature's motors, tick by tick.

The tick loop of one evaluation is the original's (model.md): one world step with the motors
at rest (the pre-step), then x0 is read; then per tick a CPG tick (Output from the state
before the update), every motor speed set, one world step. The physics engine is whichever
``body.engine`` names (``creepture_lab.model.physics``); this module only sees its protocol.

Nothing of one creature touches another: each has its own world, so a result is the same
whatever batch, position or process computed it.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import GenomeError
from . import physics
from .config import BodyConfig, LabConfig
from .cpg import CPGBatch
from .descriptors import NAMES as DESCRIPTOR_NAMES
from .descriptors import Recorder
from .feedback import Feedback
from .fitness import INVALID_FITNESS, Trial, fitness_value, resolve, worst_window_fitness
from .genome import Genome
from .numerics import PORTABLE, Numerics
from .numerics import of as numerics_of
from .physics import ANGLE, SPIN, VX, VY, X, Y

CHECK_EVERY = 30          # ticks between blow-up checks (0.5 s)
MAX_SPEED = 1000.0        # units/s; no real gait comes near it
MAX_HEIGHT = 1000.0
CONTACT_MARGIN = 0.15     # a circle this close to the ground touches it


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
    contacts: np.ndarray | None = None  # (ticks + 1, num): joint i's circle on the ground
    joint_angles: np.ndarray | None = None  # (ticks + 1, num): circle - beam angle (rad)
    # behaviour descriptors (descriptors.py) by name, for search.algorithm map-elites
    descriptors: dict[str, float] = field(default_factory=dict)


class PhaseTimer:
    """Wall time of each phase of ``simulate``'s tick loop, summed over calls: what ``bench``
    breaks an evaluation down into. ``settle`` is the pymunk engine's Box2D-style position
    passes over the first ticks; ``physics`` the engine's own steps without them."""

    PHASES = ("build", "settle", "cpg", "motors", "physics", "reads", "checks")

    def __init__(self) -> None:
        self.seconds = dict.fromkeys(self.PHASES, 0.0)
        self._last = time.perf_counter()

    def start(self) -> None:
        self._last = time.perf_counter()

    def lap(self, phase: str) -> None:
        now = time.perf_counter()
        self.seconds[phase] += now - self._last
        self._last = now


def _no_check() -> None:
    pass


def _no_lap(phase: str) -> None:
    pass


def ticks_for(seconds: float, step: float) -> int:
    return max(1, round(seconds / step))


class _Measures:
    """What the loop reads off the engine's state: distance, contacts, joint angles."""

    def __init__(self, layout: physics.Layout, terrain: physics.Terrain, measure: str,
                 numerics: Numerics) -> None:
        self.head = layout.head
        self.numerics = numerics
        self.weights = layout.masses / float(numerics.sum_last(layout.masses))
        self.com = measure == "com"
        self.feet = layout.hinge_circles
        self.beams = layout.hinge_beams
        self.all_beams = layout.beams
        self.radius = layout.body.radius
        self.terrain = terrain

    def x(self, state: np.ndarray) -> np.ndarray:
        if self.com:
            return self.numerics.weighted(state[:, :, X], self.weights)
        return state[:, self.head, X]

    def contacts(self, state: np.ndarray) -> np.ndarray:
        """(creatures, joints): 1.0 where joint i's circle touches the ground."""
        gap = self.terrain.clearance(state[:, self.feet, X], state[:, self.feet, Y],
                                     self.radius + CONTACT_MARGIN) - self.radius
        return np.asarray(gap < CONTACT_MARGIN, dtype=np.float64)

    def broken(self, state: np.ndarray) -> list[str]:
        """Per creature, why its physics is not believable any more, or ''."""
        with np.errstate(invalid="ignore"):
            ground = self.terrain.height(state[..., X])
        return broken(state, ground, self.numerics)

    def joint_angles(self, state: np.ndarray) -> np.ndarray:
        return np.asarray(state[:, self.feet, ANGLE] - state[:, self.beams, ANGLE])

    def beam_heights(self, state: np.ndarray) -> np.ndarray:
        """(creatures, beams): each beam's centre above the ground beneath it."""
        x, y = state[:, self.all_beams, X], state[:, self.all_beams, Y]
        with np.errstate(invalid="ignore"):
            return np.asarray(y - self.terrain.height(x))

    def spins(self, state: np.ndarray) -> np.ndarray:
        return np.asarray(state[:, self.feet, SPIN] - state[:, self.beams, SPIN])


def servo_rates(output: np.ndarray, angles: np.ndarray, body: BodyConfig,
                numerics: Numerics = PORTABLE) -> np.ndarray:
    """The servo drive's motor speeds (``body.drive: servo``, beyond the paper): joint i is
    driven towards a target angle that follows its CPG's output,

        theta*_i = theta_max tanh(Output_i / servo_span),  speed_i = k_s (theta*_i - theta_i)

    so, unlike the paper's speed drive (speed_i = Output_i, nearly always torque-limited),
    a joint that drifts from its posture is pulled back: the restoring force a speed-driven
    joint lacks (docs/notebook.md, "Why a gait slows")."""
    target = math.radians(body.joint_limit) * numerics.tanh(output / body.servo_span)
    return np.asarray(body.servo_gain * (target - angles))


def broken(state: np.ndarray, ground: np.ndarray | float = 0.0,
           numerics: Numerics = PORTABLE) -> list[str]:
    """Per creature, why its physics is not believable any more, or '': ``ground`` is the
    ground's height under each body (sinking below it is not believable either)."""
    finite: np.ndarray = np.isfinite(state).all(axis=(1, 2))
    with np.errstate(invalid="ignore"):
        fast = np.any(numerics.hypot(state[..., VX], state[..., VY]) > MAX_SPEED, axis=1)
        sunk = np.any(state[..., Y] < ground, axis=1)
        flown = np.any(state[..., Y] > MAX_HEIGHT, axis=1)
    out = []
    for ok, f, s, h in zip(finite.tolist(), fast.tolist(), sunk.tolist(), flown.tolist()):
        out.append("non-finite state" if not ok else "absurd speed" if f else
                   "sank through the ground" if s else "flew off" if h else "")
    return out


@dataclass(frozen=True)
class _Ticks:
    """When an evaluation stops to look: the fitness window, the requested times, the
    window's parts, the blow-up checks."""

    fit: int                      # the fitness window's last tick
    times: dict[float, int]       # requested time (s) -> its tick
    windows: list[int]            # the last tick of each part of the window
    total: int                    # ticks to simulate
    stops: set[int]               # where distance and energy are read
    checks: set[int]              # where a blow-up is looked for (the stops included)

    @classmethod
    def of(cls, config: LabConfig, times: Sequence[float]) -> _Ticks:
        fit, dt = config.fitness, config.world.step
        fit_ticks = config.fitness_ticks
        time_ticks = {t: ticks_for(t, dt) for t in times}
        windows = [round(k * fit_ticks / fit.windows) for k in range(1, fit.windows + 1)]
        total = max([fit_ticks, *time_ticks.values()])
        stops = {fit_ticks, *time_ticks.values(), *windows}
        checks = set(range(CHECK_EVERY, total + 1, CHECK_EVERY)) | stops
        return cls(fit_ticks, time_ticks, windows, total, stops, checks)


class Recording:
    """Every body's pose, the CPG outputs, the feet's contacts and the joint angles of a
    batch at every tick: what ``record`` returns and a custom measure reads."""

    def __init__(self, ticks: int, n: int, bodies: int, num: int) -> None:
        self.frames = np.empty((ticks + 1, n, bodies, 3))
        self.outputs = np.empty((ticks, n, num))
        self.contacts = np.empty((ticks + 1, n, num))
        self.angles = np.empty((ticks + 1, n, num))

    def at(self, tick: int, state: np.ndarray, measures: _Measures,
           output: np.ndarray | None = None) -> None:
        """The batch after ``tick`` (0: before the first), and the outputs that drove it."""
        if output is not None:
            self.outputs[tick - 1] = output
        self.frames[tick] = state[..., :3]
        self.contacts[tick] = measures.contacts(state)
        self.angles[tick] = measures.joint_angles(state)

    def trial(self, b: int, config: LabConfig, layout: physics.Layout, ticks: int,
              energy: float, distance: float) -> Trial:
        """Creature ``b``'s fitness window, for a custom measure."""
        return Trial(config, config.world.step, self.frames[:ticks + 1, b].copy(),
                     layout.masses, layout.beams, layout.circles, layout.head,
                     self.contacts[:ticks + 1, b] > 0.5, self.angles[:ticks + 1, b].copy(),
                     energy, distance)

    def give(self, result: Evaluation, b: int, last: int) -> None:
        """Creature ``b``'s record up to tick ``last`` (exclusive), into its result."""
        result.frames = self.frames[:last, b].copy()
        result.outputs = self.outputs[:, b].copy()
        result.contacts = self.contacts[:last, b] > 0.5
        result.joint_angles = self.angles[:last, b].copy()


class _Tally:
    """What a batch's evaluation adds up as it goes, creature by creature."""

    def __init__(self, n: int, num: int, total: int) -> None:
        self.drive_sum = np.zeros((n, num))
        self.mech_sum = np.zeros(n)
        self.at_tick = np.full((n, total + 1), np.nan)    # distance at stop ticks
        self.energy_at = np.full((n, total + 1), np.nan)  # energy at stop ticks
        self.why = [""] * n
        self.broken_at = np.full(n, total + 1)
        self.alive = np.ones(n, dtype=bool)


def simulate(genomes: Sequence[Genome], config: LabConfig, times: Sequence[float] = (),
             record: bool = False, timer: PhaseTimer | None = None,
             check: Callable[[], None] | None = None) -> list[Evaluation]:
    """Evaluate ``genomes`` under ``config``: fitness over the fitness window, plus the
    distance at each of ``times`` (s), and optionally every body's pose, the CPG outputs,
    the feet's contacts and the joint angles at every tick. ``timer`` adds up the time
    each phase of the loop takes; ``check`` is called before every tick and may raise to
    abandon the batch (the runs pass a stop's safe point). Under ``search.algorithm:
    map-elites`` each result also holds the behaviour descriptors of its fitness window
    (``descriptors``).

    With ``fitness.jitters`` K > 0 (robust fitness), each genome is evaluated with K
    jittered copies (``Genome.jittered``) in the same batch; its fitness is the
    ``jitter_quantile`` of the K + 1 fitnesses (``robust_fitness``), and everything else in
    its result (distance, energy, recording) is the genome's own."""
    fit = config.fitness
    k = fit.jitters
    if not k or not genomes:
        return _simulate(genomes, config, times, record, timer, check)
    batch = [h for g in genomes for h in (g, *g.jittered(fit.jitter, k, fit.jitter_seed))]
    results = _simulate(batch, config, times, record, timer, check)
    own = results[::k + 1]
    for i, result in enumerate(own):
        result.fitness = robust_fitness([r.fitness for r in results[i * (k + 1):(i + 1) * (k + 1)]],
                                        fit.jitter_quantile)
    return own


def robust_fitness(fitnesses: Sequence[float], quantile: float) -> float:
    """The lower ``quantile`` of ``fitnesses`` (0: the worst): the sorted value at index
    floor(quantile * (n - 1)), so no interpolation and no machine in it."""
    ranked = sorted(fitnesses)
    return ranked[math.floor(quantile * (len(ranked) - 1))]


def _simulate(genomes: Sequence[Genome], config: LabConfig, times: Sequence[float],
              record: bool, timer: PhaseTimer | None, check: Callable[[], None] | None
              ) -> list[Evaluation]:
    if not genomes:
        return []
    if timer is not None:
        timer.start()
    for g in genomes:
        if g.num != config.num:
            raise GenomeError(f"genome has {g.segments} segments but the config has "
                              f"{config.body.segments}")
    lap = timer.lap if timer is not None else _no_lap
    ticks = _Ticks.of(config, times)
    custom = resolve(config)   # a registered measure needs the whole trajectory
    world = physics.build(config, len(genomes))
    recording = Recording(ticks.total, len(genomes), len(world.layout.bodies), config.num) \
        if record or custom is not None else None
    tally, recorder = _run(genomes, config, world, ticks, recording, lap, check or _no_check)
    described = None if recorder is None else \
        recorder.descriptors(config.world.step, config.body, tally.broken_at > ticks.fit,
                             numerics_of(config.world.numerics)).tolist()
    results = [_result(b, config, world.layout, ticks, tally, recording, custom, record)
               for b in range(len(genomes))]
    if described is not None:
        for result, values in zip(results, described):
            result.descriptors = dict(zip(DESCRIPTOR_NAMES, values))
    lap("checks")
    if timer is not None:  # the engine's own account of its settle passes
        settle = float(getattr(world, "settle_seconds", 0.0))
        timer.seconds["settle"] += settle
        timer.seconds["physics"] -= settle
    return results


def _run(genomes: Sequence[Genome], config: LabConfig, world: physics.Creatures,
         ticks: _Ticks, recording: Recording | None, lap: Callable[[str], None],
         check: Callable[[], None]) -> tuple[_Tally, Recorder | None]:
    """The tick loop: CPGs, motors, physics; what the fitness needs read at its ticks."""
    n, dt = len(genomes), config.world.step
    mechanical = config.fitness.energy == "mechanical"
    numerics = numerics_of(config.world.numerics)
    measures = _Measures(world.layout, physics.Terrain.of(config.world, world.layout),
                         config.fitness.distance, numerics)
    weights = np.stack([g.weights for g in genomes])
    cpg = CPGBatch(weights, np.stack([g.initial_state for g in genomes]), config.cpg, dt,
                   numerics)
    lap("build")
    world.step()  # the pre-step, motors at rest
    lap("physics")
    state = world.state()
    x0 = measures.x(state)
    tally = _Tally(n, config.num, ticks.total)
    if recording is not None:
        recording.at(0, state, measures)
    feedback = (Feedback(config.cpg, dt, weights, cpg.state, numerics)
                if config.cpg.feedback != "none" else None)
    servo = config.body.drive == "servo"
    recorder = _recorder(config, ticks, n, world, measures, state)
    every_tick = recording is not None or feedback is not None or mechanical or servo or \
        recorder is not None

    for tick in range(1, ticks.total + 1):
        check()
        output, drive = _cpg_step(cpg, feedback, measures, state)
        if tick <= ticks.fit:
            tally.drive_sum += drive
        rates = (servo_rates(output, measures.joint_angles(state), config.body, numerics)
                 if servo else output)
        lap("cpg")
        world.set_rates(rates)
        lap("motors")
        world.step()
        lap("physics")
        if not (every_tick or tick in ticks.checks):
            continue
        state = world.state()
        if mechanical and tick <= ticks.fit:
            tally.mech_sum += numerics.sum_last(np.abs(world.motor_impulses() *
                                                       measures.spins(state)))
        if recording is not None:
            recording.at(tick, state, measures, output)
        if recorder is not None and tick <= ticks.fit:
            _describe(recorder, tick, state, measures, recording)
        lap("reads")
        if tick in ticks.checks:
            _check(tick, state, measures, world, ticks, tally, x0, mechanical)
            lap("checks")
    return tally, recorder


def _recorder(config: LabConfig, ticks: _Ticks, n: int, world: physics.Creatures,
              measures: _Measures, state: np.ndarray) -> Recorder | None:
    """Under map-elites, what records the descriptors' inputs, from the start."""
    if config.search.algorithm != "map-elites":
        return None
    recorder = Recorder(ticks.fit, n, config.num, len(world.layout.beams))
    recorder.record(0, measures.contacts(state), measures.joint_angles(state),
                    measures.beam_heights(state))
    return recorder


def _cpg_step(cpg: CPGBatch, feedback: Feedback | None, measures: _Measures,
              state: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """One CPG tick: (Output, drive), fed what was sensed after the last step."""
    signal = None
    if feedback is not None:
        signal = feedback(measures.contacts(state) if feedback.needs_contacts else None,
                          measures.joint_angles(state) if feedback.needs_angles else None)
    return cpg.step(signal)


def _describe(recorder: Recorder, tick: int, state: np.ndarray, measures: _Measures,
              recording: Recording | None) -> None:
    """What the behaviour descriptors need of this tick."""
    if recording is not None:  # read once: the recording has them already
        recorder.record(tick, recording.contacts[tick], recording.angles[tick],
                        measures.beam_heights(state))
    else:
        recorder.record(tick, measures.contacts(state), measures.joint_angles(state),
                        measures.beam_heights(state))


def _check(tick: int, state: np.ndarray, measures: _Measures, world: physics.Creatures,
           ticks: _Ticks, tally: _Tally, x0: np.ndarray, mechanical: bool) -> None:
    """Retire the creatures whose physics blew up; at a stop, read distance and energy."""
    reasons = measures.broken(state)
    for b in np.flatnonzero(tally.alive).tolist():
        if reasons[b]:
            tally.why[b], tally.broken_at[b], tally.alive[b] = reasons[b], tick, False
            world.retire(b)
    if tick in ticks.stops:
        tally.at_tick[:, tick] = np.where(tally.alive, measures.x(state) - x0, np.nan)
        tally.energy_at[:, tick] = tally.mech_sum if mechanical else \
            measures.numerics.sum_last(tally.drive_sum)


def _result(b: int, config: LabConfig, layout: physics.Layout, ticks: _Ticks, tally: _Tally,
            recording: Recording | None, custom: Any, record: bool) -> Evaluation:
    """Creature ``b``'s evaluation: eq. 6 (or its windowed form, or a custom measure)."""
    fit = config.fitness
    mechanical = fit.energy == "mechanical"
    total = numerics_of(config.world.numerics).total
    energy = float(tally.mech_sum[b]) if mechanical else total(tally.drive_sum[b].tolist())
    valid = bool(tally.broken_at[b] > ticks.fit)
    distance = float(tally.at_tick[b, ticks.fit])
    if not valid:
        fitness = INVALID_FITNESS
    elif fit.windows == 1:
        fitness = fitness_value(distance, energy, fit.gamma, config.num)
    else:
        fitness = worst_window_fitness([float(tally.at_tick[b, k]) for k in ticks.windows],
                                       [float(tally.energy_at[b, k]) for k in ticks.windows],
                                       fit.gamma, config.num)
    if custom is not None and valid and recording is not None:
        fitness = float(custom(recording.trial(b, config, layout, ticks.fit,
                                               total(tally.drive_sum[b].tolist()), distance)))
    if fit.scale != 1.0 and valid:
        fitness *= fit.scale
    result = Evaluation(fitness=fitness, distance=distance, energy=energy, valid=valid,
                        reason=tally.why[b], distances={
                            t: float(tally.at_tick[b, k]) for t, k in ticks.times.items()})
    if record and recording is not None:
        recording.give(result, b, int(min(tally.broken_at[b], ticks.total + 1)))
    return result
