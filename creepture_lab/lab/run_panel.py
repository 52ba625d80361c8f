"""The Run tab: Start / Pause / Resume / Step / Reset, the status line and progress, the
fitness chart and the diversity chart, all of the current run (a hint until it has a
generation: an empty frame reads as a broken chart)."""

from __future__ import annotations

import time
from dataclasses import replace
from typing import Any

import numpy as np
import viser
import viser.uplot as up

from .. import GenerationStats, LabEngine, Status
from . import assets
from .common import PADDING, axis, duration, generation_scale, put, scale

STATUS_EVERY = 0.25  # s between redraws of the status within one generation


def column(history: tuple[GenerationStats, ...] | list[GenerationStats], name: str) -> np.ndarray:
    values = np.array([getattr(h, name) for h in history], dtype=float)
    return np.where(np.isfinite(values), values, np.nan)


class RunPanel:
    def __init__(self, gui: viser.GuiApi, engine: LabEngine) -> None:
        self.engine = engine
        self._status_key: Status | None = None
        self._status_at = 0.0
        gui.add_markdown(assets.text("about.md"))
        self.status_md = gui.add_markdown("")
        self.progress = gui.add_progress_bar(0.0, animated=False)
        row = gui.add_button_group("Run", ("Start", "Pause", "Resume", "Step"))
        row.on_click(lambda e: {"Start": engine.start, "Pause": engine.pause,
                                "Resume": engine.resume, "Step": engine.step}
                     [e.target.value]())
        gui.add_button("Reset (same seed)", hint="New population from the same seed; applies "
                       "the settings that wait for a Reset").on_click(lambda _: engine.reset())
        gui.add_button("Reset (new seed)", hint="New population from seed + 1").on_click(
            lambda _: engine.reset(engine.pending_config().ga.seed + 1))
        self.hint = gui.add_markdown("_Press **Start**: the fitness and diversity curves grow "
                                     "here, a point a generation._")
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
        snap = engine.snapshot()
        self.show_history(snap.history)
        self.on_status(engine.status)

    # --- charts ------------------------------------------------------------------------
    @staticmethod
    def _fitness_data(history: Any) -> tuple[np.ndarray, ...]:
        return tuple(column(history, c) for c in ("generation", "best_fitness", "mean_fitness",
                                                  "worst_fitness", "best_distance"))

    @staticmethod
    def _diversity_data(history: Any) -> tuple[np.ndarray, ...]:
        return tuple(column(history, c) for c in ("generation", "weight_diversity",
                                                  "state_spread"))

    def show_history(self, history: tuple[GenerationStats, ...]) -> None:
        self.hint.visible = not history
        self.fitness_plot.visible = self.diversity_plot.visible = bool(history)
        data = self._fitness_data(history)
        scales = {"x": generation_scale(data[0]), "y": scale(*data[1:4]),
                  "d": scale(data[4])}
        if scales != self.fitness_plot.scales:
            self.fitness_plot.scales = scales
        self.fitness_plot.data = data
        div = self._diversity_data(history)
        old = self.diversity_plot.scales or {}
        x = generation_scale(div[0])
        if x != old.get("x"):
            self.diversity_plot.scales = {**old, "x": x}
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
        self.status_md.content = (
            f"**{s.state}** · generation **{s.generation} / {s.generations}**  \n"
            f"best fitness **{best}** · distance **{dist}**  \n"
            f"{s.evals_per_s:.0f} evaluations/s{eta}  \nrun: `{s.run}`{pending}")
        put(self.progress, 100.0 * s.done / s.asked if s.asked else 0.0)

    def on_event(self, event: str, payload: Any) -> None:
        if event == "status":
            self.on_status(payload)
        elif event == "generation":
            self.show_history(self.engine.snapshot().history)
        elif event == "reset":
            self.show_history(())
