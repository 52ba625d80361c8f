"""Read and write one field of many C structs in one numpy operation.

Both physics engines keep a body's pose and velocity, and a motor's target speed, as plain
numbers at fixed offsets in their C structs. Going through the Python bindings costs a
fraction of a microsecond per number, which for a batch of creatures per tick is more than
the physics itself. So we find each field's offset once, by writing a recognisable value
through the official setter and looking for it, then view the heap span that holds a batch's
structs as one numpy array and gather or scatter the fields with fancy indexing.

Every view is checked against the official getters when it is made; an engine falls back to
its per-call bindings if a field cannot be found or a check fails.
"""

from __future__ import annotations

import ctypes
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

MAX_SPAN = 1 << 30  # bytes: structs scattered wider than this are not viewed at once
PROBE_BYTES = 512   # a field is looked for in the first bytes of its struct
_CTYPES: dict[type[np.generic], Any] = {np.float64: ctypes.c_double,
                                        np.float32: ctypes.c_float,
                                        np.uint16: ctypes.c_uint16}


def find_offsets(address: int, setter: Callable[[float], None], dtype: type[np.generic],
                 values: tuple[float, float] = (1234.5, -8765.25)) -> list[int]:
    """Offsets, in the struct at ``address``, of every field that took both values that
    ``setter`` wrote (a setter may write a value to several fields: the caller picks)."""
    ctype = _CTYPES[dtype]
    size = ctypes.sizeof(ctype)
    found = []
    for off in range(0, PROBE_BYTES, size):
        cell = ctypes.cast(address + off, ctypes.POINTER(ctype))
        setter(values[0])
        first = cell[0]
        setter(values[1])
        if first == values[0] and cell[0] == values[1]:
            found.append(off)
    return found


def read_field(address: int, offset: int, dtype: type[np.generic]) -> float:
    return float(ctypes.cast(address + offset, ctypes.POINTER(_CTYPES[dtype]))[0])


class StructFields:
    """Numbered fields of many structs of one type, as one strided view of the heap.

    ``addresses``: the structs' base addresses, in the order callers index them;
    ``offsets``: byte offset of each field. ``gather()`` returns (structs, fields);
    ``scatter(field, values)`` writes one field of every struct.
    """

    def __init__(self, addresses: Sequence[int], offsets: Sequence[int],
                 dtype: type[np.generic]) -> None:
        self.dtype = np.dtype(dtype)
        item = self.dtype.itemsize
        addrs = np.asarray(addresses, dtype=np.int64)
        offs = np.asarray(offsets, dtype=np.int64)
        cells = addrs[:, None] + offs[None, :]
        base = int(cells.min())
        span = int(cells.max()) - base + item
        if span > MAX_SPAN or ((cells - base) % item).any():
            raise ValueError("structs too scattered to view as one array")
        buffer = (ctypes.c_char * span).from_address(base)
        self.view: np.ndarray = np.frombuffer(memoryview(buffer), dtype=self.dtype)
        self.index = (cells - base) // item      # (structs, fields): cells of the view

    def gather(self) -> np.ndarray:
        return np.asarray(self.view[self.index])

    def gather_field(self, field: int) -> np.ndarray:
        return np.asarray(self.view[self.index[:, field]])

    def scatter(self, field: int, values: np.ndarray) -> None:
        self.view[self.index[:, field]] = values

    def scatter_all(self, values: np.ndarray) -> None:
        """``values`` (structs, fields)."""
        self.view[self.index] = values
