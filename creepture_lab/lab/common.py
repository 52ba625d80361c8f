"""What the lab's panels share: telling a client something, checking a value a client sent,
fixed chart scales and colours."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
import viser
import viser.uplot as up

PALETTE = ("#d6761f", "#3b82c4", "#2f9e44", "#ae3ec9", "#f59f00", "#0ca678", "#e8590c",
           "#5c7cfa", "#c2255c", "#495057")


def colour(k: int) -> str:
    return PALETTE[k % len(PALETTE)]


class Notifier:
    """Notifications to one client, or to everyone."""

    def __init__(self, server: viser.ViserServer) -> None:
        self.server = server

    def __call__(self, client: viser.ClientHandle | None, title: str, body: str,
                 ok: bool = False, loading: bool = False, everyone: bool = False) -> Any:
        """``client`` None (a connection viser has not registered yet) tells nobody."""
        targets = list(self.server.get_clients().values()) if everyone else \
            [client] if client is not None else []
        handle = None
        for c in targets:
            handle = c.add_notification(title, body, loading=loading,
                                        auto_close_seconds=None if loading else 6.0,
                                        color="green" if ok else ("blue" if loading else "red"))
        return handle


Notify = Callable[..., Any]


def put(handle: Any, value: Any) -> None:
    """Set a GUI handle's value (viser's setter; mypy cannot see asymmetric properties)."""
    handle.value = value


def guarded(handle: Any, ok: Callable[[Any], bool], notify: Notify,
            apply: Callable[[viser.GuiEvent], None]) -> None:
    """Run ``apply`` when a client changes ``handle`` to a value ``ok`` accepts; refuse and
    revert anything else (a modified client can send anything)."""
    last_good = [handle.value]

    def changed(event: viser.GuiEvent) -> None:
        if event.client_id is None:  # our own assignment, not a client's
            return
        if not ok(handle.value):
            notify(event.client, "Value refused", f"{handle.label}: {handle.value!r}")
            handle.value = last_good[0]
            return
        last_good[0] = handle.value
        apply(event)

    handle.on_update(changed)


def number_in(value: Any, lo: float, hi: float) -> bool:
    return not isinstance(value, bool) and isinstance(value, (int, float)) and \
        math.isfinite(value) and lo <= value <= hi


def whole_in(value: Any, lo: int, hi: int) -> bool:
    return number_in(value, lo, hi) and float(value).is_integer()


def scale(*columns: np.ndarray, pad: float = 0.06, least: float = 1.0) -> up.Scale:
    """A fixed uPlot scale spanning the finite values of ``columns``, padded and snapped
    outwards to a round step, so the range (and the chart) changes rarely. viser's uPlot
    does not re-fit auto scales after its data grows from empty, so ranges are sent."""
    finite = [c[np.isfinite(c)] for c in columns if len(c)]
    values = np.concatenate(finite) if finite else np.zeros(0)
    lo, hi = (float(values.min()), float(values.max())) if values.size else (0.0, 1.0)
    if hi - lo < least:
        mid = (lo + hi) / 2 if pad else lo
        lo, hi = (mid - least / 2, mid + least / 2) if pad else (lo, lo + least)
    margin = (hi - lo) * pad
    lo, hi = lo - margin, hi + margin
    if pad:
        step = 10 ** np.floor(np.log10(hi - lo)) / 2
        lo, hi = np.floor(lo / step) * step, np.ceil(hi / step) * step
    return up.Scale(time=False, auto=False, range=(float(lo), float(hi)))


def generation_scale(generations: np.ndarray) -> up.Scale:
    """An x scale for generations that grows in round steps, so a chart is not rebuilt
    every generation (a rebuild costs a slow browser a frame or two)."""
    last = float(np.nanmax(generations)) if len(generations) else 0.0
    step = 10 if last <= 100 else 50 if last <= 500 else 250
    return up.Scale(time=False, auto=False, range=(0.0, float(max(step, np.ceil(last / step)
                                                                     * step))))


def x_scale(values: np.ndarray, against: str) -> up.Scale:
    """``generation_scale``, or for evaluations its like in steps of 1,000 to 25,000."""
    if against == "generation":
        return generation_scale(values)
    last = float(np.nanmax(values)) if len(values) else 0.0
    step = 1000 if last <= 10_000 else 5000 if last <= 50_000 else 25_000
    return up.Scale(time=False, auto=False,
                    range=(0.0, float(max(step, np.ceil(last / step) * step))))


AGAINST = ("generation", "evaluations")  # what a chart's x axis counts


def axis(label: str, scale_name: str | None = None, side: int | None = None,
         size: float = 64) -> up.Axis:
    """An axis wide enough for labels such as '-1,000' (uPlot's default clips them)."""
    spec: Any = {"label": label, "size": size}
    if scale_name is not None:
        spec["scale"] = scale_name
    if side is not None:
        spec.update(side=side, grid={"show": False})
    return up.Axis(**spec)


def cursor_band(x: np.ndarray, t: float) -> np.ndarray:
    """A narrow plateau at t on a 0-1 scale: drawn filled, it reads as a vertical cursor."""
    band = np.zeros(len(x))
    if len(x) > 1:
        i = int(np.clip(np.searchsorted(x, t), 1, len(x) - 1))
        band[i - 1:i + 1] = 1.0
    return band


def cursor_series() -> up.Series:
    return up.Series(label="now", stroke="#e03131", fill="rgba(224,49,49,0.35)", scale="c",
                     width=0)


CURSOR_SCALE = up.Scale(auto=False, range=(0.0, 1.0))
PADDING = (16, 12, 0, 4)  # px: room for the top tick label (uPlot clips it otherwise)


def duration(seconds: float) -> str:
    seconds = round(seconds)
    return f"{seconds // 60} min {seconds % 60:02d} s" if seconds >= 60 else f"{seconds} s"
