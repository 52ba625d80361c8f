"""The Runs tab: every run directory under the lab's ``--out`` (its own ``run-NNN`` and any
that ``evolve`` or ``experiment`` wrote there), with status, generations, best fitness and
distance of its best genome and how its settings differ from the defaults (``runs_table``);
ticked runs overlay their curves in one chart (a hint stands in for it while none is
ticked); a chosen run's changes of settings are listed in order, its settings load into
Settings, and its best (or the best of any stretch of its settings) into the playback. It
rescans every few seconds, so it follows runs as they grow."""

from __future__ import annotations

import logging
import threading
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import viser
import viser.uplot as up

from .. import (
    Change,
    CreeptureError,
    GenerationStats,
    LabConfig,
    LabRunner,
    RunLock,
    SavedGenome,
    load_config,
    load_genome,
    read_changes,
    read_history,
    stretch_file,
    values_at,
)
from .common import AGAINST, PADDING, Notify, axis, colour, scale, x_scale
from .playback_panel import PlaybackPanel
from .runs_table import Row, change_list, table
from .settings_panel import SettingsPanel

log = logging.getLogger(__name__)

RESCAN_EVERY = 2.0   # s
MAX_RUNS = 200
MAX_DEPTH = 4        # directories below --out searched for runs
NONE = "-"
HINT = "_Tick a run above to overlay its curves here._"
RUN_BEST = "the run (best.yaml)"


@dataclass
class RunInfo:
    path: Path
    name: str
    size: int                      # of its history.csv when read
    history: list[GenerationStats]
    config: LabConfig | None
    best: SavedGenome | None       # its best.yaml, if readable
    changes: list[Change]


def read_best(path: Path) -> SavedGenome | None:
    try:
        return load_genome(path)
    except CreeptureError:
        return None


def overlay_x(histories: list[Any], against: str) -> np.ndarray:
    """The overlay's shared x: generations 1..longest, or every run's evaluation counts."""
    if against == "generation":
        length = max((len(h) for h in histories), default=0)
        return np.arange(1, length + 1, dtype=float)
    counts = {float(r.evaluations) for h in histories for r in h}
    return np.array(sorted(counts))


def overlay_y(history: Any, name: str, x: np.ndarray, against: str) -> np.ndarray:
    """A run's column at the shared x: by generation, or against evaluations its value
    at the last generation within each count (NaN before its first and after its last)."""
    values = np.array([getattr(r, name) for r in history], dtype=float)
    values = np.where(np.isfinite(values), values, np.nan)
    y = np.full(len(x), np.nan)
    if not len(values):
        return y
    if against == "generation":
        gens = np.array([r.generation for r in history], dtype=int)
        ok = (gens >= 1) & (gens <= len(x))
        y[gens[ok] - 1] = values[ok]
        return y
    return values_at(np.array([r.evaluations for r in history], dtype=float), values, x)


def find_runs(root: Path) -> list[Path]:
    """Directories under ``root`` holding a run (a history.csv), sorted by name."""
    found: list[Path] = []

    def walk(path: Path, depth: int) -> None:
        if len(found) >= MAX_RUNS or depth > MAX_DEPTH:
            return
        try:
            entries = sorted(p for p in path.iterdir() if p.is_dir())
        except OSError:
            return
        if (path / "history.csv").is_file():
            found.append(path)
        for p in entries:
            if not p.name.startswith("."):
                walk(p, depth + 1)

    walk(root, 0)
    return found


class RunsPanel:
    def __init__(self, gui: viser.GuiApi, engine: LabRunner, settings: SettingsPanel,
                 playback: PlaybackPanel, notify: Notify) -> None:
        self.gui, self.engine, self.settings, self.playback = gui, engine, settings, playback
        self._notify = notify
        self.root = engine.root
        self._runs: dict[Path, RunInfo] = {}
        self._ticks: dict[Path, viser.GuiCheckboxHandle] = {}
        self._lock = threading.Lock()
        self._stop = threading.Event()
        gui.add_markdown(f"Runs under `{self.root}`: tick them to compare their curves.")
        self.table = gui.add_html("")
        self.overlay_folder = gui.add_folder("Overlay")
        self.hint = gui.add_markdown(HINT)
        self.against = gui.add_dropdown("plot against", AGAINST, initial_value="generation",
                                        hint="The overlay's x axis: generations, or "
                                        "evaluations (the best found within N of them), to "
                                        "compare searches whose generations differ in size")
        self.against.on_update(lambda _: self._draw())
        self.chart = gui.add_uplot(
            (np.zeros(0), np.zeros(0)), (up.Series(label="generation"),
                                         up.Series(label="(tick runs)")),
            title="Best fitness (solid) and best distance (dashed)", height=260,
            padding=PADDING,
            axes=(axis("generation", size=40), axis("best fitness"),
                  axis("best distance", "d", side=1)), visible=False)
        self.chosen = gui.add_dropdown("Run", (NONE,), initial_value=NONE)
        self.chosen.on_update(lambda _: self._show_chosen())
        self.changes = gui.add_html("")
        self.stretch = gui.add_dropdown("Best of", (RUN_BEST,), initial_value=RUN_BEST,
                                        hint="The run's best, or the best of one stretch of "
                                        "its settings (each change starts the next)")
        gui.add_button("Load its settings", hint="Into Settings: from the next generation; "
                       "segments, engine, terrain and seed at the next Reset"
                       ).on_click(self._load_settings)
        gui.add_button("Show its best", hint="The best chosen above in the playback, under "
                       "the config it was scored under").on_click(self._show_best)
        self.refresh()
        self._thread = threading.Thread(target=self._rescan, name="creepture-runs",
                                        daemon=True)
        self._thread.start()

    # --- scanning ------------------------------------------------------------------------
    def _rescan(self) -> None:
        while not self._stop.wait(RESCAN_EVERY):
            try:
                self.refresh()
            except Exception:  # a run directory half-written by someone else: next time
                log.exception("rescanning runs failed")

    def refresh(self) -> None:
        """Re-read what changed on disk and redraw."""
        with self._lock:
            changed = False
            paths = find_runs(self.root)
            for path in paths:
                size = (path / "history.csv").stat().st_size
                old = self._runs.get(path)
                if old is not None and old.size == size:
                    continue
                try:
                    config: LabConfig | None = load_config(path / "config.yaml")
                except CreeptureError:
                    config = None
                name = str(path.relative_to(self.root)) if path != self.root else path.name
                self._runs[path] = RunInfo(path, name, size,
                                           read_history(path / "history.csv"), config,
                                           read_best(path / "best.yaml"), read_changes(path))
                changed = True
            for gone in set(self._runs) - set(paths):
                del self._runs[gone]
                changed = True
            for path in paths:
                if path not in self._ticks:
                    with self.overlay_folder:
                        box = self.gui.add_checkbox(self._runs[path].name, False)
                    box.on_update(self._on_tick_for(box))
                    self._ticks[path] = box
            names = (NONE, *(self._runs[p].name for p in paths))
            if tuple(self.chosen.options) != names:
                self.chosen.options = names
            self._table(paths)
            if changed:
                self._draw()
                self._show_chosen()

    def _status(self, run: RunInfo) -> str:
        if run.path == self.engine.snapshot().run:
            return "this lab"
        if RunLock.held_by_other(run.path):
            return "writing"
        generations = run.history[-1].generation if run.history else 0
        if run.config is not None and generations >= run.config.ga.generations:
            return "finished"
        return "stopped" if generations else "empty"

    def _table(self, paths: list[Path]) -> None:
        rows = []
        for p in paths:
            run = self._runs[p]
            h = run.history
            of = f"/{run.config.ga.generations}" if run.config is not None else ""
            result = run.best.result if run.best is not None and h else {}
            rows.append(Row(run.name, self._status(run), f"{h[-1].generation if h else 0}{of}",
                            result.get("fitness"), result.get("distance"), run.config,
                            1 + len({c.stretch for c in run.changes if c.stretch > 1})))
        content = table(rows)
        if self.table.content != content:
            self.table.content = content

    # --- the overlay ---------------------------------------------------------------------
    def _on_tick_for(self, box: viser.GuiCheckboxHandle) -> Callable[[viser.GuiEvent], None]:
        return lambda event: self._ticked(event, box)

    def _ticked(self, event: viser.GuiEvent, box: viser.GuiCheckboxHandle) -> None:
        if event.client_id is not None and not isinstance(box.value, bool):
            box.value = False
            return
        with self._lock:
            self._draw()

    def ticked(self) -> list[RunInfo]:
        return [self._runs[p] for p, box in self._ticks.items()
                if box.value is True and p in self._runs]

    def _draw(self) -> None:
        runs = self.ticked()
        self.hint.visible, self.chart.visible = not runs, bool(runs)
        if not runs:
            return
        against = str(self.against.value)
        x = overlay_x([r.history for r in runs], against)
        ys, series = [], [up.Series(label=against)]
        for k, run in enumerate(runs):
            for name, dashed in (("best_fitness", False), ("best_distance", True)):
                ys.append(overlay_y(run.history, name, x, against))
                label = f"{run.name} {'distance' if dashed else 'fitness'}"
                series.append(up.Series(label=label, stroke=colour(k), width=1.8,
                                        scale="d" if dashed else "y",
                                        **({"dash": (6.0, 4.0)} if dashed else {})))
        self.chart.series = tuple(series)
        self.chart.axes = (axis(against, size=40), *tuple(self.chart.axes or ())[1:])
        self.chart.scales = {"x": x_scale(x, against), "y": scale(*ys[0::2]),
                             "d": scale(*ys[1::2])}
        self.chart.data = (x, *ys)

    # --- actions -------------------------------------------------------------------------
    def _selected(self, event: viser.GuiEvent) -> RunInfo | None:
        name = self.chosen.value
        run = next((r for r in self._runs.values() if r.name == name), None)
        if run is None:
            self._notify(event.client, "No run chosen", "Choose a run first.")
        return run

    def _load_settings(self, event: viser.GuiEvent) -> None:
        run = self._selected(event)
        if run is None:
            return
        if run.config is None:
            self._notify(event.client, "Cannot load", f"{run.name} has no readable config.yaml")
            return
        self.engine.load_config(run.config)
        self.settings.show(self.engine.pending_config())
        self._notify(event.client, f"Settings of {run.name}", "From the next generation; "
                     "segments, engine, terrain and seed at the next Reset.", ok=True)

    def _show_chosen(self) -> None:
        """The chosen run's changes of settings, and its stretches to pick a best from."""
        run = next((r for r in self._runs.values() if r.name == self.chosen.value), None)
        content = "" if run is None else change_list(run.changes)
        if self.changes.content != content:
            self.changes.content = content
        stretches = sorted({1, *(c.stretch for c in run.changes)}) \
            if run is not None and run.changes else []
        options = (RUN_BEST, *(f"stretch {k}" for k in stretches
                               if run is not None and (run.path / stretch_file(k)).is_file()))
        if tuple(self.stretch.options) != options:
            self.stretch.options = options

    def _show_best(self, event: viser.GuiEvent) -> None:
        run = self._selected(event)
        if run is None:
            return
        choice = self.stretch.value
        name = "best.yaml" if choice == RUN_BEST else stretch_file(int(choice.split()[-1]))
        try:
            saved = load_genome(run.path / name)
        except (CreeptureError, ValueError) as exc:
            self._notify(event.client, "Cannot show", str(exc))
            return
        what = "best" if choice == RUN_BEST else f"best of {choice}"
        self.playback.show_genome(saved.genome, saved.config, f"{what} of {run.name}")

    def on_event(self, event: str, payload: Any) -> None:
        pass  # it reads the disk, where every run (the lab's own included) is

    def close(self) -> None:
        self._stop.set()
