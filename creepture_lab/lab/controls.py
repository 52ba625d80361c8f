"""The settings panel: one control per config key, built from the config's own metadata.

A change is sent to the engine as a proposal (validated there against the config's ranges,
and here against the control's own), applied from the next generation, or at Reset for the
settings that change the genome. A refused value is reverted and the sender is told why.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import viser

from ..config import LabConfig, field_info
from ..errors import ConfigError


@dataclass(frozen=True)
class Control:
    key: str
    label: str
    kind: str          # slider | number | dropdown
    lo: float = 0.0
    hi: float = 1.0
    step: float = 0.01


SECTIONS: tuple[tuple[str, tuple[Control, ...]], ...] = (
    ("Table 1: CPG", (
        Control("cpg.tau", "tau", "slider", 0.05, 5.0, 0.01),
        Control("cpg.tau_prime", "tau'", "slider", 0.05, 5.0, 0.01),
        Control("cpg.beta", "beta", "slider", 0.0, 20.0, 0.1),
        Control("cpg.w0", "w0", "slider", 0.0, 10.0, 0.1),
        Control("cpg.ue", "ue", "slider", -5.0, 5.0, 0.1),
        Control("cpg.m1", "m1", "slider", 0.0, 2000.0, 10.0),
        Control("cpg.m2", "m2", "slider", 0.0, 2000.0, 10.0),
    )),
    ("Table 2: GA", (
        Control("ga.population", "population", "number", 2, 2000, 1),
        Control("ga.generations", "max generations", "number", 1, 100_000, 1),
        Control("ga.elites", "elites", "number", 1, 1999, 1),
        Control("ga.crossover_rate", "crossover rate", "slider", 0.0, 1.0, 0.01),
        Control("ga.mutation_rate", "mutation rate", "slider", 0.0, 1.0, 0.005),
        Control("ga.mutation_range", "mutation range", "slider", 0.0, 0.5, 0.005),
        Control("ga.crossover", "crossover", "dropdown"),
        Control("ga.points", "crossover points", "number", 1, 64, 1),
        Control("ga.seed", "seed", "number", 0, 2**31 - 1, 1),
    )),
    ("Fitness", (
        Control("fitness.seconds", "window (s)", "slider", 1.0, 120.0, 1.0),
        Control("fitness.gamma", "gamma", "number", 0.0, 10.0, 0.001),
        Control("fitness.distance", "distance", "dropdown"),
        Control("fitness.energy", "energy", "dropdown"),
    )),
    ("Beyond the paper", (
        Control("cpg.feedback", "contact feedback", "dropdown"),
        Control("cpg.feedback_gain", "feedback gain", "slider", 0.0, 5.0, 0.05),
        Control("fitness.windows", "fitness windows", "number", 1, 12, 1),
    )),
    ("Body and world", (
        Control("body.segments", "segments", "slider", 1, 12, 1),
        Control("body.motor_torque", "motor torque", "slider", 0.0, 5000.0, 10.0),
        Control("body.friction", "friction", "slider", 0.0, 3.0, 0.05),
        Control("body.gravity", "gravity", "slider", -30.0, 0.0, 0.1),
    )),
)


def value_of(config: LabConfig, key: str) -> Any:
    section, name = key.split(".")
    return getattr(getattr(config, section), name)


class SettingsPanel:
    """Builds the controls under the current GUI container and keeps them in sync."""

    def __init__(self, gui: viser.GuiApi, config: LabConfig,
                 propose: Callable[[str, Any], Any], current: Callable[[], LabConfig],
                 notify: Callable[[viser.ClientHandle | None, str, str], None]) -> None:
        self._propose, self._current, self._notify = propose, current, notify
        self.handles: dict[str, Any] = {}
        self.controls = {c.key: c for _, group in SECTIONS for c in group}
        for title, group in SECTIONS:
            with gui.add_folder(title):
                for control in group:
                    self.handles[control.key] = self._add(gui, control,
                                                          value_of(config, control.key))

    def _add(self, gui: viser.GuiApi, c: Control, value: Any) -> Any:
        info = field_info(c.key)
        when = "Needs a Reset (new population)." if info["reset"] else \
            "Applies from the next generation."
        hint = f"{info['doc'][0].upper()}{info['doc'][1:]}; paper: {info['default']!r}. {when}"
        if c.kind == "dropdown":
            handle = gui.add_dropdown(c.label, info["choices"], initial_value=value, hint=hint)
        elif c.kind == "slider":
            handle = gui.add_slider(c.label, c.lo, c.hi, c.step, value, hint=hint)
        else:
            handle = gui.add_number(c.label, value, min=c.lo, max=c.hi, step=c.step, hint=hint)

        @handle.on_update
        def _(event: viser.GuiEvent) -> None:
            if event.client_id is None:  # our own update (a revert, a load): not a proposal
                return
            self._changed(c, handle, event.client)

        return handle

    def _changed(self, c: Control, handle: Any, client: viser.ClientHandle) -> None:
        value = handle.value
        try:
            if c.kind != "dropdown":
                if isinstance(value, bool) or not isinstance(value, (int, float)) or \
                        not math.isfinite(value) or not c.lo <= value <= c.hi:
                    raise ConfigError(f"{c.label} must be in [{c.lo:g}, {c.hi:g}]; got {value!r}")
                if field_info(c.key)["type"] is int:
                    if float(value) != int(value):
                        raise ConfigError(f"{c.label} must be a whole number; got {value!r}")
                    value = int(value)
            self._propose(c.key, value)
        except ConfigError as exc:
            self._notify(client, "Setting refused", str(exc))
            self.revert(c.key)

    def revert(self, key: str) -> None:
        """Show the value the engine will use (after a refusal)."""
        self.handles[key].value = value_of(self._current(), key)

    def show(self, config: LabConfig) -> None:
        """Set every control to ``config`` (paper defaults, an uploaded config)."""
        for key, handle in self.handles.items():
            value = value_of(config, key)
            if handle.value != value:
                handle.value = value
