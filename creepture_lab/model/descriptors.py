"""Behaviour descriptors: what kind of gait a genome makes, the axes of MAP-Elites' map.

Each is computed from what the simulation measures at every tick of the fitness window (tick
0, after the pre-step, to its last tick): the circles' contacts with the ground, the joint
angles and the beams' heights. Each is normalised to [0, 1] (clipped), so that a grid over
any two of them has fixed bounds:

- ``front_duty``, ``back_duty``: the duty factor (Cully et al. 2015 use one per leg) of the
  front and of the back half of the chain: the fraction of ticks x circles during which a
  circle touches the ground. Joints num/2 .. num-1 drive the front half's circles (the head
  is the last), joints 0 .. num/2-1 the back half's.
- ``frequency``: the gait's dominant frequency: the peak above 0 Hz of the power spectrum of
  the joint angles (each with its linear trend removed and a Hann window applied, the
  spectra summed over the joints), divided by ``FREQUENCY_MAX``. The spectrum's bins are
  1 / window apart (0.05 Hz for 20 s).
- ``height``: the posture: the beams' mean height above the ground beneath them, in circle
  diameters (2 R; the beams start at R, so about 0.5).
- ``swing``: the joints' mean standard deviation of angle over the window, divided by the
  joint limit (a joint swinging between its limits has 1).

The simulation computes them inside the evaluation, for ``search.algorithm: map-elites``
(``Evaluation.descriptors``), so they come back from worker processes and Dask with the
fitness. The functions here take arrays with time first, so they can be checked on any
recorded or made-up gait.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .config import DESCRIPTORS as CONFIG_NAMES
from .config import BodyConfig
from .numerics import NATIVE, Numerics

FREQUENCY_MAX = 1.0  # Hz: the top of the frequency axis (the gaits of Table 1's CPGs: 0.05-0.6)


@dataclass(frozen=True)
class Descriptor:
    """One behaviour descriptor: its name (a config value) and what it measures."""

    name: str
    summary: str


NAMES: tuple[str, ...] = CONFIG_NAMES  # the names, one tuple: the config's choices
SUMMARIES = {
    "front_duty": "fraction of the time the front half's circles touch the ground",
    "back_duty": "fraction of the time the back half's circles touch the ground",
    "frequency": f"dominant frequency of the joint angles / {FREQUENCY_MAX:g} Hz",
    "height": "mean height of the beams above the ground / circle diameter",
    "swing": "mean standard deviation of the joint angles / joint limit",
}
DESCRIPTORS = tuple(Descriptor(name, SUMMARIES[name]) for name in NAMES)


# Each function takes one creature's arrays, time first, and reduces a copy laid out one
# signal per contiguous row: numpy's sums depend on the memory layout, and a descriptor must
# not depend on which batch (or worker) the creature was simulated in.

def _rows(series: np.ndarray) -> np.ndarray:
    """(ticks, signals) -> a contiguous float64 copy, (signals, ticks)."""
    return np.ascontiguousarray(np.asarray(series, dtype=np.float64).T)


def duty_factor(contacts: np.ndarray) -> float:
    """Fraction of ticks x circles in contact: contacts (ticks, circles)."""
    c = np.asarray(contacts)
    return int(np.count_nonzero(c)) / c.size if c.size else 0.0


def detrended(rows: np.ndarray) -> np.ndarray:
    """Each row of (signals, ticks) less its least-squares line."""
    t = np.arange(rows.shape[-1], dtype=np.float64)
    t -= t.mean()
    centred = rows - rows.mean(axis=-1, keepdims=True)
    denominator = float((t * t).sum())
    if not denominator:
        return np.asarray(centred)
    return np.asarray(centred - ((centred * t).sum(axis=-1, keepdims=True) / denominator) * t)


def hann(ticks: int, numerics: Numerics = NATIVE) -> np.ndarray:
    """The Hann window, 0.5 + 0.5 cos(pi n / (M - 1)) for n = 1 - M, 3 - M, ..., M - 1 (as
    np.hanning), its cosine the numerics' own: numpy's cos is its SIMD code, by CPU."""
    if numerics is NATIVE or ticks < 2:
        return np.hanning(ticks)
    n = np.arange(1 - ticks, ticks, 2)
    return np.asarray(0.5 + 0.5 * numerics.sincos(np.pi * n / (ticks - 1))[1])


def dominant_frequency(series: np.ndarray, dt: float, numerics: Numerics = NATIVE) -> float:
    """The peak above 0 Hz of the summed power spectra of ``series`` (ticks, signals),
    sampled every ``dt`` s, each signal detrended and Hann-windowed; 0 if nothing moves.
    (numpy's FFT, pocketfft, has no CPU dispatch.)"""
    rows = detrended(_rows(series))
    ticks = rows.shape[-1]
    power = (np.abs(np.fft.rfft(rows * hann(ticks, numerics), axis=-1)) ** 2).sum(axis=0)[1:]
    if power.size == 0 or not power.max() > 0:
        return 0.0
    return float(np.fft.rfftfreq(ticks, dt)[1 + int(np.argmax(power))])


def mean_height(heights: np.ndarray) -> float:
    """Mean over ticks and beams: heights (ticks, beams)."""
    return float(_rows(heights).ravel().mean())


def swing(angles: np.ndarray, limit_degrees: float) -> float:
    """The joints' mean standard deviation of angle / the limit: angles (ticks, joints)."""
    spread: list[float] = _rows(angles).std(axis=-1).tolist()
    return float(sum(spread) / len(spread) / math.radians(limit_degrees))


def describe(contacts: np.ndarray, angles: np.ndarray, heights: np.ndarray, dt: float,
             body: BodyConfig, numerics: Numerics = NATIVE) -> np.ndarray:
    """Every descriptor (``NAMES`` order) of one creature, normalised to [0, 1]:
    ``contacts`` and ``angles`` are (ticks, joints), ``heights`` the beams' (ticks, beams)."""
    half = contacts.shape[-1] // 2
    values = np.array([duty_factor(contacts[:, half:]), duty_factor(contacts[:, :half]),
                       dominant_frequency(angles, dt, numerics) / FREQUENCY_MAX,
                       mean_height(heights) / (2 * body.radius),
                       swing(angles, body.joint_limit)])
    return np.asarray(np.clip(values, 0.0, 1.0))


class Recorder:
    """What the descriptors need of a batch of creatures, recorded tick by tick over the
    fitness window (ticks + 1 samples, from tick 0)."""

    def __init__(self, ticks: int, creatures: int, joints: int, beams: int) -> None:
        self.contacts = np.zeros((ticks + 1, creatures, joints), dtype=bool)
        self.angles = np.zeros((ticks + 1, creatures, joints))
        self.heights = np.zeros((ticks + 1, creatures, beams))

    def record(self, tick: int, contacts: np.ndarray, angles: np.ndarray,
               heights: np.ndarray) -> None:
        self.contacts[tick] = contacts > 0.5
        self.angles[tick] = angles
        self.heights[tick] = heights

    def descriptors(self, dt: float, body: BodyConfig, valid: np.ndarray,
                    numerics: Numerics = NATIVE) -> np.ndarray:
        """(creatures, descriptors); NaN for a creature whose physics broke in the window
        (what it recorded after that is not a gait)."""
        out = np.full((len(valid), len(NAMES)), np.nan)
        for b in np.flatnonzero(valid).tolist():
            out[b] = describe(self.contacts[:, b], self.angles[:, b], self.heights[:, b], dt,
                              body, numerics)
        return out
