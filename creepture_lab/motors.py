"""Set every motor rate of a batch of creatures in one numpy operation.

Calling ``cpSimpleMotorSetRate`` once per joint per tick costs more than a third of a
microsecond each through cffi: for a 4-segment creature that is half the physics' own cost.
Chipmunk keeps a SimpleMotor's rate as a plain double at a fixed offset in its struct, so
instead we find that offset once (by writing through the official setter and looking), view
the heap span that holds the batch's motors as one float64 array, and scatter the rates into
it. Only the rate fields are ever written. Every use is checked against
``cpSimpleMotorGetRate``; if anything does not match, the per-call setter is used instead.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import cache

import numpy as np
import pymunk
from pymunk._chipmunk import ffi, lib

_MAX_SPAN = 1 << 30  # bytes: beyond this the motors are too scattered to view at once


@cache
def rate_offset() -> int | None:
    """Byte offset of ``rate`` in chipmunk's cpSimpleMotor, or None if it cannot be found."""
    a, b = pymunk.Body(1, 1), pymunk.Body(1, 1)
    motor = pymunk.SimpleMotor(a, b, 0.0)
    ptr = motor._constraint  # noqa: SLF001
    addr = int(ffi.cast("uintptr_t", ptr))
    # The rate follows the cpConstraint header (104 bytes on 64-bit builds): scan no further
    # than a plausible struct size, stopping at the first match.
    for off in range(0, 256, 8):
        probe = ffi.cast("double *", addr + off)
        lib.cpSimpleMotorSetRate(ptr, 1234.5678125)
        first = probe[0]
        lib.cpSimpleMotorSetRate(ptr, -8765.4321875)
        if first == 1234.5678125 and probe[0] == -8765.4321875:
            return off
    return None


class MotorRates:
    """Writes a flat array of rates into the given motors, in order."""

    def __init__(self, motors: Sequence[pymunk.SimpleMotor]) -> None:
        self._ptrs = [m._constraint for m in motors]  # noqa: SLF001
        self._motors = list(motors)  # keep the structs alive while we hold their addresses
        self._view: np.ndarray | None = None
        off = rate_offset()
        if off is None or not self._ptrs:
            return
        addrs = np.array([int(ffi.cast("uintptr_t", p)) + off for p in self._ptrs],
                         dtype=np.int64)
        base, span = int(addrs.min()), int(addrs.max() - addrs.min()) + 8
        if span > _MAX_SPAN or ((addrs - base) % 8).any():
            return
        # A view only; numpy touches nothing but the indexed elements.
        self._view = np.frombuffer(ffi.buffer(ffi.cast("char *", base), span), np.float64)
        self._index = (addrs - base) // 8
        probe = np.linspace(-3.0, 3.0, len(self._ptrs))
        self.set(probe)
        if [lib.cpSimpleMotorGetRate(p) for p in self._ptrs] != probe.tolist():
            self._view = None

    @property
    def vectorised(self) -> bool:
        return self._view is not None

    def set(self, rates: np.ndarray) -> None:
        """``rates``: one value per motor, in the order the motors were given."""
        if self._view is not None:
            self._view[self._index] = rates.ravel()
        else:
            for ptr, rate in zip(self._ptrs, rates.ravel().tolist()):
                lib.cpSimpleMotorSetRate(ptr, rate)
