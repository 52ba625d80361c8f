"""The Run tab: one primary button that does what the run can do next (Start, Pause,
Resume, or Extend a finished run by N generations), Step, the quieter Resets, the status
line and progress, the fitness chart with a mark at each change of settings, and the
diversity chart, all of the current run (a hint until it has a generation: an empty frame
reads as a broken chart). A button is enabled only when it can act."""

from __future__ import annotations

import time
from dataclasses import replace
from typing import Any

import numpy as np
import viser
import viser.uplot as up

from .. import Change, ConfigError, GenerationStats, LabRunner, Status, describe_changes
from . import assets
from .common import (
    AGAINST,
    PADDING,
    Notify,
    axis,
    duration,
    generation_scale,
    put,
    scale,
    x_scale,
)

STATUS_EVERY = 0.25  # s between redraws of the status within one generation
MARKS = 8            # changes of settings marked on the fitness chart (the latest)
MARK = "#e03131"
EXTEND_BY = 50       # generations a finished run is offered
PRIMARY = {"idle": ("Start", viser.Icon.PLAYER_PLAY), "running": ("Pause",
                                                                  viser.Icon.PLAYER_PAUSE),
           "paused": ("Resume", viser.Icon.PLAYER_PLAY),
           "finished": ("Extend", viser.Icon.PLAYER_TRACK_NEXT)}


def column(history: tuple[GenerationStats, ...] | list[GenerationStats], name: str) -> np.ndarray:
    values = np.array([getattr(h, name) for h in history], dtype=float)
    return np.where(np.isfinite(values), values, np.nan)


def mark_series(history: Any, changes: tuple[Change, ...]) -> list[tuple[str, np.ndarray]]:
    """The latest MARKS generations where settings changed, as (label, column): a point at
    the best fitness of the generation a change took effect, NaN elsewhere; the label
    names what changed (a change before the first generation is the run's start)."""
    generations = column(history, "generation")
    best = column(history, "best_fitness")
    at = sorted({c.generation for c in changes if c.generation > 1})[-MARKS:]
    out = []
    for generation in at:
        y = np.where(generations == generation, best, np.nan)
        if np.isfinite(y).any():
            text = describe_changes([c for c in changes if c.generation == generation])
            out.append((f"g{generation}: {text[:48]}", y))
    return out


class RunPanel:
    def __init__(self, gui: viser.GuiApi, engine: LabRunner, notify: Notify) -> None:
        self.engine, self._notify = engine, notify
        self._status_key: Status | None = None
        self._status_at = 0.0
        self._marks: tuple[str, ...] = ()
        gui.add_markdown(assets.text("about.md"))
        self.status_md = gui.add_markdown("")
        self.progress = gui.add_progress_bar(0.0, animated=False)
        self.primary = gui.add_button("Start", icon=viser.Icon.PLAYER_PLAY,
                                      hint="Start, pause or resume the run; a finished run "
                                      "is extended by the generations below")
        self.primary.on_click(self._primary)
        self.extend_by = gui.add_number("extend by", EXTEND_BY, min=1, max=100_000, step=10,
                                        hint="Generations to add to a finished run",
                                        visible=False)
        self.step_button = gui.add_button("Step", icon=viser.Icon.PLAYER_SKIP_FORWARD,
                                          color="gray", hint="One generation, then pause")
        self.step_button.on_click(lambda _: engine.step())
        self.resets = (
            gui.add_button("Reset (same seed)", color="gray", hint="New population from the "
                           "same seed; applies the settings that wait for a Reset"),
            gui.add_button("Reset (new seed)", color="gray",
                           hint="New population from seed + 1"))
        self.resets[0].on_click(lambda _: engine.reset())
        self.resets[1].on_click(lambda _: engine.reset(engine.pending_config().ga.seed + 1))
        self.hint = gui.add_markdown("_Press **Start**: the fitness and diversity curves grow "
                                     "here, a point a generation._")
        self.against = gui.add_dropdown(
            "plot against", AGAINST, initial_value=self._default_against(),
            hint="The charts' x axis: generations, or evaluations (to compare searches "
            "whose generations differ in size; CMA-ES runs start with it)")
        self.against.on_update(lambda _: self._redraw())
        self.fitness_plot = gui.add_uplot(
            self._fitness_data(()),
            (up.Series(label="generation"),
             up.Series(label="best", stroke="#d6761f", width=2),
             up.Series(label="mean", stroke="#3b82c4", width=1.5),
             up.Series(label="worst", stroke="#9aa0a6", width=1),
             up.Series(label="best distance", stroke="#2f9e44", width=1.5, scale="d")),
            title="Fitness per generation", height=240, padding=PADDING,
            scales={"x": generation_scale(np.zeros(0)), "y": scale(), "d": scale()},
            axes=(axis("generation", size=40), axis("fitness"),
                  axis("distance", "d", side=1)))
        self.diversity_plot = gui.add_uplot(
            self._diversity_data(()),
            (up.Series(label="generation"),
             up.Series(label="weights (Hamming)", stroke="#ae3ec9", width=1.5),
             up.Series(label="initial states (sd)", stroke="#0ca678", width=1.5, scale="s")),
            title="Genotype diversity", height=190, padding=PADDING,
            scales={"x": generation_scale(np.zeros(0)),
                    "y": up.Scale(auto=False, range=(0.0, 1.0)),
                    "s": up.Scale(auto=False, range=(0.0, 0.6))},
            axes=(axis("generation", size=40), axis("Hamming"),
                  axis("state sd", "s", side=1)))
        self.show_history(engine.snapshot().history, engine.snapshot().changes)
        self.on_status(engine.status)

    # --- buttons -----------------------------------------------------------------------
    def _primary(self, event: viser.GuiEvent) -> None:
        state = self.engine.status.state
        if state == "running":
            self.engine.pause()
        elif state == "finished":
            try:
                self.engine.extend(int(self.extend_by.value))
            except (ConfigError, TypeError, ValueError) as exc:
                self._notify(event.client, "Cannot extend", str(exc))
        else:
            self.engine.start()

    def _buttons(self, s: Status) -> None:
        """Each button says what it does now, and is enabled only if it can act."""
        label, icon = PRIMARY.get(s.state, PRIMARY["idle"])
        if s.state == "finished":
            label = f"Extend by {int(self.extend_by.value)} generations"
        if self.primary.label != label:
            self.primary.label, self.primary.icon = label, icon
        self.extend_by.visible = s.state == "finished"
        self.step_button.disabled = s.state in ("running", "finished")
        empty = s.generation == 0 and not s.pending
        for button in self.resets:
            button.disabled = empty
    # --- charts ------------------------------------------------------------------------
    def _default_against(self) -> str:
        """Evaluations for a search whose generations are not the GA's."""
        cma = self.engine.snapshot().config.search.algorithm == "cma-es"
        return "evaluations" if cma else "generation"

    def _redraw(self) -> None:
        snap = self.engine.snapshot()
        self.show_history(snap.history, snap.changes)

    def _x(self) -> str:
        return str(self.against.value)

    def _fitness_data(self, history: Any) -> tuple[np.ndarray, ...]:
        return tuple(column(history, c) for c in (self._x(), "best_fitness", "mean_fitness",
                                                  "worst_fitness", "best_distance"))

    def _diversity_data(self, history: Any) -> tuple[np.ndarray, ...]:
        return tuple(column(history, c) for c in (self._x(), "weight_diversity",
                                                  "state_spread"))

    def _label_x(self, plot: Any) -> None:
        """The x axis's label: what the charts are plotted against."""
        against = self._x()
        axes = (axis(against, size=40), *tuple(plot.axes or ())[1:])
        if tuple(plot.axes or ())[:1] != axes[:1]:
            plot.axes = axes
            plot.series = (up.Series(label=against), *tuple(plot.series)[1:])

    def show_history(self, history: tuple[GenerationStats, ...],
                     changes: tuple[Change, ...] = ()) -> None:
        self.hint.visible = not history
        self.fitness_plot.visible = self.diversity_plot.visible = bool(history)
        data = self._fitness_data(history)
        marks = mark_series(history, changes)
        labels = tuple(label for label, _ in marks)
        if labels != self._marks:  # a new change: one more marked series
            self._marks = labels
            self.fitness_plot.series = (*tuple(self.fitness_plot.series)[:5], *(
                up.Series(label=label, stroke=MARK, width=0, points={
                    "show": True, "size": 11, "fill": MARK, "stroke": "#ffffff", "width": 1.5})
                for label in labels))
        scales = {"x": x_scale(data[0], self._x()), "y": scale(*data[1:4]),
                  "d": scale(data[4])}
        if scales != self.fitness_plot.scales:
            self.fitness_plot.scales = scales
        self._label_x(self.fitness_plot)
        self.fitness_plot.data = (*data, *(y for _, y in marks))
        div = self._diversity_data(history)
        old = self.diversity_plot.scales or {}
        x = x_scale(div[0], self._x())
        if x != old.get("x"):
            self.diversity_plot.scales = {**old, "x": x}
        self._label_x(self.diversity_plot)
        self.diversity_plot.data = div

    # --- status ------------------------------------------------------------------------
    def on_status(self, s: Status) -> None:
        # Progress arrives per chunk: redraw at most every STATUS_EVERY seconds unless the
        # generation or state changed, so slow clients are not flooded.
        now = time.monotonic()
        key = replace(s, done=0, asked=0, evals_per_s=0.0, eta_seconds=None)
        if key == self._status_key and now - self._status_at < STATUS_EVERY:
            return
        self._status_key, self._status_at = key, now
        best = "-" if s.best_fitness is None else f"{s.best_fitness:.3f}"
        dist = "-" if s.best_distance is None else f"{s.best_distance:.2f}"
        eta = "" if s.eta_seconds is None else f" · ETA {duration(s.eta_seconds)}"
        pending = "" if not s.pending else "  \nPending until Reset: " + ", ".join(
            f"{k} = {v}" for k, v in s.pending.items())
        stretch = "" if s.stretch == 1 else f" · settings: stretch {s.stretch}"
        self.status_md.content = (
            f"**{s.state}** · generation **{s.generation} / {s.generations}**{stretch}  \n"
            f"best fitness **{best}** · distance **{dist}**  \n"
            f"{s.evals_per_s:.0f} evaluations/s{eta}  \nrun: `{s.run}`{pending}")
        put(self.progress, 100.0 * s.done / s.asked if s.asked else 0.0)
        self._buttons(s)

    def on_event(self, event: str, payload: Any) -> None:
        if event == "status":
            self.on_status(payload)
        elif event in ("generation", "changes"):
            snap = self.engine.snapshot()
            self.show_history(snap.history, snap.changes)
        elif event == "reset":
            put(self.against, self._default_against())
            self.show_history(())
