"""Fitness: the paper's eq. 6, fitness = distance - gamma * energy / num (the built-in
measure ``eq6``), the windowed variant, and your own measures.

Your own fitness: measures registered under a name that a config chooses
(``fitness.measure``), computed from the record of one evaluation (``Trial``).

    # my_fitness.py
    import creepture_lab as cl

    @cl.register_fitness("com_speed")
    def com_speed(trial: cl.Trial) -> float:
        x = trial.centre_of_mass()[:, 0]
        return (x[-1] - x[0]) / trial.seconds - 0.1 * trial.heights().mean()

    # config: fitness: {measure: com_speed, plugin: my_fitness}

A measure is a plain function of the trial, so it is as deterministic as the simulation. It
runs wherever the evaluation runs: worker processes and Dask workers do not share your
script's memory, so name the module that registers it in ``fitness.plugin``; every process
imports it before evaluating. A config naming a measure that no process can find fails with
one clear line. The paper's eq. 6 is the built-in ``eq6`` (and needs no recording).
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..errors import ConfigError
from .config import LabConfig

BUILT_IN = "eq6"

Measure = Callable[["Trial"], float]
_REGISTRY: dict[str, Measure] = {}

INVALID_FITNESS = float("-inf")
"""The fitness of a creature whose physics blew up: below every real score."""


def fitness_value(distance: float, energy: float, gamma: float, num: int) -> float:
    """Eq. 6. ``num`` is the number of joints (2 * segments), as in the original."""
    return distance - gamma * energy / num


def worst_window_fitness(distances: list[float], energies: list[float], gamma: float,
                         num: int) -> float:
    """Beyond the paper: the window cut in W equal parts, fitness = W x the worst part's
    eq. 6. ``distances`` and ``energies`` are cumulative at the end of each part. A gait that
    keeps going scores its full distance; one that stalls in any part scores low."""
    parts, d0, e0 = [], 0.0, 0.0
    for d, e in zip(distances, energies):
        parts.append(fitness_value(d - d0, e - e0, gamma, num))
        d0, e0 = d, e
    return len(parts) * min(parts)


@dataclass(frozen=True)
class Trial:
    """One creature's evaluation over its fitness window: what a fitness measure sees.

    ``frames`` (ticks + 1, bodies, 3) holds x, y and angle of every body at every tick, from
    the start (after the pre-step) to the end of the window; bodies in the layout's order
    (per segment: beam, right circle, left circle), ``beams``, ``circles`` and ``head``
    index them. ``contacts`` (ticks + 1, joints) is True where joint i's circle touches the
    ground; ``joint_angles`` the same shape, in radians. ``drive_energy`` is the paper's
    energy (sum of |y2 - y1|) over the window, ``distance`` the paper's distance (the head's,
    or the centre of mass's, as the config says)."""

    config: LabConfig
    dt: float
    frames: np.ndarray
    masses: np.ndarray
    beams: np.ndarray
    circles: np.ndarray
    head: int
    contacts: np.ndarray
    joint_angles: np.ndarray
    drive_energy: float
    distance: float

    @property
    def seconds(self) -> float:
        return (len(self.frames) - 1) * self.dt

    def centre_of_mass(self) -> np.ndarray:
        """(ticks + 1, 2): the creature's centre of mass."""
        w = self.masses / self.masses.sum()
        return np.stack([(self.frames[..., 0] * w).sum(axis=1),
                         (self.frames[..., 1] * w).sum(axis=1)], axis=1)

    def heights(self) -> np.ndarray:
        """(ticks + 1,): the centre of mass's height."""
        return self.centre_of_mass()[:, 1]


def register_fitness(name: str) -> Callable[[Measure], Measure]:
    """Register ``fn(trial) -> float`` as the fitness measure ``name`` (a decorator)."""
    if not isinstance(name, str) or not name.isidentifier() or name == BUILT_IN:
        raise ConfigError(f"a fitness measure needs a Python identifier other than "
                          f"{BUILT_IN!r} for a name; got {name!r}")

    def register(fn: Measure) -> Measure:
        _REGISTRY[name] = fn
        return fn

    return register


def fitness_measures() -> tuple[str, ...]:
    """The measures a config can name here: ``eq6`` and every registered one."""
    return (BUILT_IN, *sorted(_REGISTRY))


def resolve(config: LabConfig) -> Measure | None:
    """The config's measure (None: eq. 6), importing ``fitness.plugin`` first if given.
    Raises a one-line ConfigError if it cannot be found in this process."""
    fit = config.fitness
    if fit.measure == BUILT_IN:
        return None
    if fit.measure not in _REGISTRY and fit.plugin:
        try:
            importlib.import_module(fit.plugin)
        except ImportError as exc:
            raise ConfigError(f"fitness.plugin {fit.plugin!r} cannot be imported here "
                              f"({exc}): install it where the evaluations run") from None
    found = _REGISTRY.get(fit.measure)
    if found is None:
        where = f" by fitness.plugin {fit.plugin!r}" if fit.plugin else \
            " (set fitness.plugin to the module that registers it, so workers import it)"
        raise ConfigError(f"fitness.measure {fit.measure!r} is not registered in this process"
                          f"{where}; known: {', '.join(fitness_measures())}")
    return found
