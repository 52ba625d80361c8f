"""The ground, engine-neutral: a polyline y = h(x) that both engines build as static edges.

``world.terrain`` is one of:

- ``flat``: one edge at y = 0 over x in +-ground_half_length (the paper's ground);
- ``slope``: flat under the creature, then rising at ``slope_angle`` ahead (falling behind);
- ``steps``: flat under the creature, then a step of ``stair_height`` every
  ``stair_spacing`` ahead; flat behind;
- ``rough``: flat under the creature, then bumps of amplitude up to ``rough_amplitude`` and
  lengths around ``rough_wavelength`` (a sum of sines with phases from ``terrain_seed``),
  eased in over one wavelength, from x = -ROUGH_BEHIND to ROUGH_AHEAD; flat beyond.

The starting pad (flat, y = 0) spans the creature and PAD on either side, so every creature
starts exactly as on flat ground. The same config gives the same vertices everywhere.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ..config import WorldConfig
from ..numerics import PORTABLE, Numerics
from ..numerics import of as numerics_of
from .layout import Layout

PAD = 4.0            # flat ground beyond the creature's ends at the start
ROUGH_BEHIND = 250.0
ROUGH_AHEAD = 1000.0
ROUGH_SINES = 8


@dataclass(frozen=True, eq=False)
class Terrain:
    """Vertices of the ground polyline, left to right (x strictly increasing, except at the
    vertical risers of steps)."""

    xs: np.ndarray
    ys: np.ndarray
    flat: bool
    numerics: Numerics = PORTABLE  # for clearance's hypot

    @classmethod
    def of(cls, world: WorldConfig, layout: Layout) -> Terrain:
        half = world.ground_half_length
        xs_body = [p.x for p in layout.bodies]
        left = min(xs_body) - layout.body.radius - PAD
        right = max(xs_body) + layout.body.radius + PAD
        kind, numerics = world.terrain, numerics_of(world.numerics)
        if kind == "flat":
            return cls(np.array([-half, half]), np.zeros(2), True, numerics)
        if kind == "slope":
            rise = numerics.scalar_tan(math.radians(world.slope_angle))
            xs = np.array([-half, left, right, half])
            ys = np.array([(-half - left) * rise, 0.0, 0.0, (half - right) * rise])
            return cls(xs, ys, False, numerics)
        if kind == "steps":
            edges = np.arange(right, half, world.stair_spacing)
            px: list[float] = [-half]
            py: list[float] = [0.0]
            for k, x in enumerate(edges.tolist()):
                px += [x, x]
                py += [k * world.stair_height, (k + 1) * world.stair_height]
            px.append(half)
            py.append(len(edges) * world.stair_height)
            return cls(np.array(px), np.array(py), False, numerics)
        return cls._rough(world, left, right)

    @classmethod
    def _rough(cls, world: WorldConfig, left: float, right: float) -> Terrain:
        half = world.ground_half_length
        wavelength, amplitude = world.rough_wavelength, world.rough_amplitude
        rng = np.random.default_rng(world.terrain_seed)
        lengths = wavelength * rng.uniform(0.5, 2.0, ROUGH_SINES)
        phases = rng.uniform(0.0, 2 * math.pi, ROUGH_SINES)
        weights = rng.uniform(0.5, 1.0, ROUGH_SINES)
        lo, hi = max(-half, min(left, -ROUGH_BEHIND)), min(half, max(right, ROUGH_AHEAD))
        spacing = wavelength / 4
        inner = np.concatenate([np.arange(lo, left, spacing), [left, right],
                                np.arange(right + spacing, hi, spacing), [hi]])
        numerics = numerics_of(world.numerics)
        angles = 2 * math.pi * inner[:, None] / lengths + phases
        waves = numerics.weighted(numerics.sincos(angles)[0], weights)
        # The highest bump is the amplitude; eased in from the pad, out at the rough ends.
        ease = np.clip(np.minimum.reduce([np.maximum(left - inner, inner - right),
                                          inner - lo, hi - inner]) / wavelength, 0.0, 1.0)
        ys = amplitude * ease * waves / np.abs(waves).max()
        xs = np.concatenate([[-half] if lo > -half else [], inner, [half] if hi < half else []])
        ys = np.concatenate([[0.0] if lo > -half else [], ys, [0.0] if hi < half else []])
        return cls(xs, ys, False, numerics)

    # --- queries ---------------------------------------------------------------------------
    @cached_property
    def _segments(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        return self.xs[:-1], self.ys[:-1], self.xs[1:], self.ys[1:]

    def height(self, x: np.ndarray) -> np.ndarray:
        """h(x), the ground's height under each x (the upper side of a riser)."""
        if self.flat:
            return np.zeros_like(x)
        return np.asarray(np.interp(x, self.xs, self.ys))

    def clearance(self, x: np.ndarray, y: np.ndarray, reach: float) -> np.ndarray:
        """Distance from each point to the ground (negative below it), looking at the
        segments within ``reach`` in x."""
        if self.flat:
            return np.asarray(y - 0.0)
        x0, y0, x1, y1 = self._segments
        lo = np.searchsorted(self.xs, x - reach, side="left") - 1
        hi = np.searchsorted(self.xs, x + reach, side="right")
        width = int(np.max(hi - lo)) + 1
        idx = np.clip(lo[..., None] + np.arange(width), 0, len(x0) - 1)
        ax, ay, bx, by = x0[idx], y0[idx], x1[idx], y1[idx]
        dx, dy = bx - ax, by - ay
        px, py = x[..., None] - ax, y[..., None] - ay
        length2 = dx * dx + dy * dy
        t = np.clip(np.divide(px * dx + py * dy, length2, out=np.zeros_like(px),
                              where=length2 > 0), 0.0, 1.0)
        distance = self.numerics.hypot(px - t * dx, py - t * dy).min(axis=-1)
        below = y < self.height(x)
        return np.asarray(np.where(below, -distance, distance))
