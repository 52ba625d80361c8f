"""The Settings tab: a preset chooser, and one control per config key, built from the
config's own metadata.

A typed or dragged value is sent to the engine whole, when it is committed (Enter, leaving
the box, releasing the slider: ``commit``), as a proposal (validated there against the
config's ranges, and here against the control's own), applied from the next generation, or
at Reset for the settings that change the genome. A refused value leaves the box and the
run as they were, and the sender is told why in one line.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any

import viser

from .. import (
    ENGINES,
    PRESETS,
    ConfigError,
    LabConfig,
    LabRunner,
    check_engine,
    field_info,
    fitness_measures,
    load_config,
    resolve_measure,
)
from .commit import Committed, committed
from .common import Notify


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
        Control("ga.mutation", "state mutation", "dropdown"),
        Control("ga.state_grid", "initial-state grid", "number", 0.0, 0.5, 0.001),
        Control("ga.seed", "seed", "number", 0, 2**31 - 1, 1),
    )),
    ("Fitness", (
        Control("fitness.seconds", "window (s)", "slider", 1.0, 300.0, 1.0),
        Control("fitness.gamma", "gamma", "number", 0.0, 10.0, 0.001),
        Control("fitness.distance", "distance", "dropdown"),
        Control("fitness.energy", "energy", "dropdown"),
        Control("fitness.measure", "fitness measure", "dropdown"),
    )),
    ("Beyond the paper", (
        Control("cpg.feedback", "feedback", "dropdown"),
        Control("cpg.feedback_gain", "feedback gain", "slider", -5.0, 5.0, 0.05),
        Control("cpg.feedback_tau", "feedback tau (s)", "slider", 0.01, 5.0, 0.01),
        Control("cpg.feedback_gains", "feedback per CPG", "dropdown"),
        Control("fitness.windows", "fitness windows", "number", 1, 12, 1),
        Control("fitness.window", "window kind", "dropdown"),
        Control("fitness.min_seconds", "shortest random window (s)", "slider", 1.0, 300.0,
                1.0),
    )),
    ("Search", (
        Control("search.algorithm", "search", "dropdown"),
        Control("search.descriptor_x", "map axis I", "dropdown"),
        Control("search.descriptor_y", "map axis J", "dropdown"),
        Control("search.cells_x", "cells along I", "number", 1, 100, 1),
        Control("search.cells_y", "cells along J", "number", 1, 100, 1),
        Control("search.batch", "map-elites batch", "number", 1, 2000, 1),
        Control("search.emitter", "map-elites children", "dropdown"),
        Control("search.tournament", "parent tournament", "number", 1, 100, 1),
        Control("search.emitters", "CMA-MAE instances", "number", 1, 100, 1),
        Control("search.learning_rate", "CMA-MAE threshold rate", "slider", 0.001, 1.0,
                0.001),
        Control("search.patience", "CMA-MAE patience (generations)", "number", 1, 1000, 1),
        Control("search.fitness_emitters", "CMA-MAE instances ranking by fitness", "number",
                0, 100, 1),
        Control("search.sigma", "CMA-ES step size", "slider", 0.01, 2.0, 0.01),
        Control("search.cma_population", "CMA-ES population (0: default)", "number", 0,
                2000, 1),
        Control("search.restart", "CMA-ES restart when stalled", "dropdown"),
        Control("search.stall_generations", "stalled after (generations, 0: auto)", "number",
                0, 100_000, 1),
        Control("genome.encoding", "genes", "dropdown"),
        Control("genome.wave_states", "wave genes' initial states", "dropdown"),
        Control("genome.switch_after", "direct genes after (0: never)", "number", 0,
                100_000, 1),
        Control("genome.switch_from", "direct genes start from", "dropdown"),
        Control("genome.switch_patience", "or sooner, when stalled for (0: never)", "number",
                0, 100_000, 1),
        Control("genome.switch_sigma", "CMA-ES step after the switch (0: as before)",
                "slider", 0.0, 2.0, 0.01),
    )),
    ("Body", (
        Control("body.engine", "physics engine", "dropdown"),
        Control("body.segments", "segments", "slider", 1, 12, 1),
        Control("body.motor_torque", "motor torque", "slider", 0.0, 5000.0, 10.0),
        Control("body.friction", "friction", "slider", 0.0, 3.0, 0.05),
        Control("body.first_beam_friction", "first beam friction", "slider", 0.0, 3.0, 0.05),
        Control("body.drive", "joint drive", "dropdown"),
        Control("body.servo_gain", "servo gain (1/s)", "slider", 0.5, 100.0, 0.5),
        Control("body.servo_span", "servo span", "slider", 10.0, 1000.0, 10.0),
    )),
    ("World and terrain", (
        Control("world.gravity", "gravity", "slider", -30.0, 0.0, 0.1),
        Control("world.terrain", "terrain", "dropdown"),
        Control("world.slope_angle", "slope angle (deg)", "slider", -30.0, 30.0, 0.5),
        Control("world.stair_height", "step height", "slider", -3.0, 3.0, 0.05),
        Control("world.stair_spacing", "step spacing", "slider", 1.0, 50.0, 0.5),
        Control("world.rough_amplitude", "roughness", "slider", 0.0, 4.0, 0.05),
        Control("world.rough_wavelength", "bump length", "slider", 1.0, 40.0, 0.5),
        Control("world.terrain_seed", "terrain seed", "number", 0, 2**31 - 1, 1),
        Control("world.terrain_draw", "terrain per generation", "dropdown"),
    )),
)


def value_of(config: LabConfig, key: str) -> Any:
    return config.value(key)


def number_text(value: Any) -> str:
    """How a number box shows a value: whole numbers without a point, floats in full."""
    return str(value) if isinstance(value, int) else repr(float(value))


def parse(c: Control, value: Any) -> int | float:
    """A control's draft as the number it stands for, or a one-line ConfigError."""
    if isinstance(value, str):
        try:
            value = float(value.strip().replace(",", ""))
        except ValueError:
            raise ConfigError(f"{c.label} must be a number; got {value!r}") from None
    if isinstance(value, bool) or not isinstance(value, (int, float)) or \
            not math.isfinite(value) or not c.lo <= value <= c.hi:
        raise ConfigError(f"{c.label} must be in [{c.lo:g}, {c.hi:g}]; got {value!r}")
    if field_info(c.key)["type"] is int:
        if float(value) != int(value):
            raise ConfigError(f"{c.label} must be a whole number; got {value!r}")
        return int(value)
    return float(value)


class SettingsPanel:
    """Builds the Settings tab and keeps its controls in sync with the engine. Sliders and
    number boxes apply a value when it is committed (``commit``), dropdowns when chosen."""

    def __init__(self, gui: viser.GuiApi, engine: LabRunner, notify: Notify) -> None:
        self.engine, self._notify = engine, notify
        self.handles: dict[str, Any] = {}
        self.fields: dict[str, Committed] = {}
        self.controls = {c.key: c for _, group in SECTIONS for c in group}
        self.preset = gui.add_dropdown("Preset", PRESETS, initial_value=PRESETS[0],
                                       hint="paper: Tables 1 and 2 on the original body; "
                                       "original: the original program as it ran (gain 720, "
                                       "first-beam friction 0.2, its GA operators); "
                                       "original-main: with its 70 elites and 1900-tick window; "
                                       "lab: paper evolved by HybrID (wave genes, then direct "
                                       "after 30 generations), serve's default")
        gui.add_button("Load preset", hint="Its settings from the next generation; the ones "
                       "that need a Reset wait for it").on_click(self._load_preset)
        config = engine.pending_config()
        for title, group in SECTIONS:
            with gui.add_folder(title, expand_by_default=title.startswith("Table")):
                for control in group:
                    self.handles[control.key] = self._add(gui, control,
                                                          value_of(config, control.key))

    def _load_preset(self, event: viser.GuiEvent) -> None:
        name = self.preset.value
        if name not in PRESETS:  # a modified client
            self._notify(event.client, "Value refused", f"Preset: {name!r}")
            return
        config = load_config(name)
        self.engine.load_config(config)
        self.show(self.engine.pending_config())
        self._notify(event.client, f"Preset {name}", "From the next generation; segments, "
                     "engine, terrain and seed at the next Reset.", ok=True)

    def _add(self, gui: viser.GuiApi, c: Control, value: Any) -> Any:
        info = field_info(c.key)
        when = "Needs a Reset (new population)." if info["reset"] else \
            "Applies from the next generation."
        hint = f"{info['doc'][0].upper()}{info['doc'][1:]}; default: {info['default']!r}. " \
            f"{when}" + ("" if c.kind == "dropdown" else " Enter or leaving the box applies it.")
        if c.kind == "dropdown":
            return self._dropdown(gui, c, value, hint)
        shown = self._shown(c)
        if c.kind == "slider":
            def make() -> Any:
                return gui.add_slider(c.label, c.lo, c.hi, c.step, value, hint=hint)
        else:
            def make() -> Any:
                return gui.add_text(c.label, number_text(value), hint=hint)
        field = committed(gui, make, c.label,
                          lambda draft, _client: self._propose(c, parse(c, draft)), shown,
                          self._notify)
        self.fields[c.key] = field
        return field.handle

    def _shown(self, c: Control) -> Callable[[], Any]:
        """What a control shows of the value in force (a number box shows text)."""
        if c.kind == "number":
            return lambda: number_text(value_of(self.engine.pending_config(), c.key))
        return lambda: value_of(self.engine.pending_config(), c.key)

    def _dropdown(self, gui: viser.GuiApi, c: Control, value: Any, hint: str) -> Any:
        info = field_info(c.key)
        choices = info["choices"] if "choices" in info else \
            tuple(dict.fromkeys((*fitness_measures(), value)))  # registered measures
        handle = gui.add_dropdown(c.label, choices, initial_value=value, hint=hint)

        @handle.on_update
        def _(event: viser.GuiEvent) -> None:
            if event.client_id is None:  # our own update (a revert, a load): not a proposal
                return
            try:
                self._choose(c, handle.value)
            except ConfigError as exc:
                self._notify(event.client, "Setting refused", str(exc))
                self.revert(c.key)

        return handle

    def _choose(self, c: Control, value: Any) -> None:
        if c.key == "body.engine" and value in ENGINES:
            check_engine(self.engine.pending_config().with_value(c.key, value).body)
        elif c.key == "fitness.measure":
            resolve_measure(self.engine.pending_config().with_value(c.key, value))
        self._propose(c, value)

    def _propose(self, c: Control, value: Any) -> None:
        self.engine.propose(c.key, value)

    def revert(self, key: str) -> None:
        """Show the value the engine will use (after a refusal)."""
        if key in self.fields:
            self.fields[key].show(self._shown(self.controls[key])(), force=True)
        else:
            self.handles[key].value = value_of(self.engine.pending_config(), key)

    def show(self, config: LabConfig, keys: Iterable[str] | None = None) -> None:
        """Set every control (or those of ``keys``) to ``config`` (a preset, an uploaded
        config, a run's)."""
        for key in self.handles if keys is None else [k for k in keys if k in self.handles]:
            handle = self.handles[key]
            value = value_of(config, key)
            if self.controls[key].kind == "number":
                value = number_text(value)
            if handle.value != value:
                handle.value = value

    def on_event(self, event: str, payload: Any) -> None:
        if event == "reset":
            self.show(self.engine.pending_config())
        elif event == "changes":  # only the keys that changed: a box being typed in keeps
            self.show(self.engine.pending_config(), [c.key for c in payload])  # its draft
