"""Physics engines behind one face.

An engine simulates a batch of creatures, each alone in its own world, all built from the
same engine-neutral ``Layout`` (the original's body) and ``WorldConfig``. The simulation
loop (``creepture_lab.model.simulation``) drives any engine through the ``Creatures`` protocol and
never knows which one runs: CPG, fitness, blow-up guard and recording live above it.

``body.engine`` names the engine: ``pymunk`` (the default) or ``box2d`` (the original
program's engine, through the optional ``box2d`` package).
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from ...errors import ConfigError
from ..config import TERRAINS, BodyConfig, LabConfig, WorldConfig
from .layout import Layout
from .terrain import Terrain

ENGINES = ("pymunk", "box2d")

# Columns of Creatures.state(): pose and velocity of every body.
X, Y, ANGLE, VX, VY, SPIN = range(6)


class Creatures(Protocol):
    """A batch of ``count`` creatures of one layout, each in its own world."""

    layout: Layout
    count: int

    def set_rates(self, rates: np.ndarray) -> None:
        """Motor target speeds (count, joints) in rad/s: positive turns a joint's circle
        counter-clockwise relative to its beam (the paper's Output sign)."""

    def step(self) -> None:
        """Advance every creature not retired by one world step."""

    def state(self) -> np.ndarray:
        """(count, bodies, 6): x, y, angle, vx, vy, angular velocity, bodies in
        ``layout.bodies`` order; retired creatures keep their last state."""

    def motor_impulses(self) -> np.ndarray:
        """(count, joints): each motor's impulse in the last step (torque x dt)."""

    def retire(self, creature: int) -> None:
        """Stop stepping one creature (its physics blew up)."""


def _engine_module(name: str):  # type: ignore[no-untyped-def]
    if name == "pymunk":
        from . import _pymunk

        return _pymunk
    if name == "box2d":
        try:
            from . import _box2d
        except ImportError:
            raise ConfigError("body.engine: box2d needs the box2d package: "
                              "pip install 'creepture-lab[box2d]'") from None
        return _box2d
    raise ConfigError(f"body.engine must be one of {', '.join(ENGINES)}; got {name!r}")


def build(config: LabConfig, count: int) -> Creatures:
    """``count`` creatures of ``config.body`` in ``config.world``, at rest, on the engine
    that ``config.body.engine`` names."""
    module = _engine_module(config.body.engine)
    creatures: Creatures = module.build(Layout.of(config.body), config.world, count)
    return creatures


def floor_seconds(config: LabConfig, count: int, ticks: int) -> float:
    """Wall time of the engine's bare world steps for ``count`` creatures over ``ticks``
    ticks at constant motor speeds: the physics floor that ``bench`` compares against."""
    module = _engine_module(config.body.engine)
    return float(module.floor_seconds(Layout.of(config.body), config.world, count, ticks))


def check_engine(body: BodyConfig) -> None:
    """Raise a one-line ConfigError now if ``body.engine`` cannot run here."""
    _engine_module(body.engine)


__all__ = [
    "ANGLE",
    "ENGINES",
    "SPIN",
    "TERRAINS",
    "VX",
    "VY",
    "Creatures",
    "Layout",
    "Terrain",
    "WorldConfig",
    "X",
    "Y",
    "build",
    "check_engine",
    "floor_seconds",
]
