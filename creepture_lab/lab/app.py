"""The lab page: run control and status, settings, live charts, 3D playback, files.

The page observes the engine (events) and sends it commands; it never touches the run.
viser's GUI and scene state are shared by every client, so a new tab or a reload shows the
current run, curves and playback as they are.
"""

from __future__ import annotations

import logging
import math
import threading
import time
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor
from dataclasses import replace
from typing import Any

import numpy as np
import viser
import viser.uplot as up

from ..config import LabConfig
from ..engine import LabEngine, Status
from ..errors import CreeptureError
from ..evaluation import worker_context
from ..genome import Genome, SavedGenome
from ..run import GenerationStats, history_csv
from . import assets
from .controls import SettingsPanel
from .export import playback_html
from .playback import Playback, Recording, record
from .scene import CAMERA_LOOK_AT, CAMERA_POSITION, CreatureScene

log = logging.getLogger(__name__)

SHOW_MODES = ("best so far", "best of a generation", "top K of the current generation",
              "uploaded genome")
SPEEDS = ("0.25x", "0.5x", "1x", "2x", "4x", "8x")
LENGTHS = ("20 s", "40 s", "60 s")
CURSOR_EVERY = 0.2  # s of wall time between updates of the CPG chart's cursor
STATUS_EVERY = 0.25  # s between redraws of the status within one generation


class Lab:
    def __init__(self, server: viser.ViserServer, engine: LabEngine) -> None:
        self.server, self.engine = server, engine
        self._uploaded: tuple[Genome, LabConfig] | None = None
        self._recorder = ThreadPoolExecutor(1, thread_name_prefix="creepture-record")
        # Playback re-simulations run in their own process: physics in this process would
        # hold the GIL and make the page and the playback clock stutter.
        self._simulator = ProcessPoolExecutor(1, mp_context=worker_context())
        self._record_lock = threading.Lock()
        self._record_ticket = 0
        self._last_cursor = 0.0
        self._status_key: Status | None = None
        self._status_at = 0.0
        self._cpg_cache: tuple[int, np.ndarray, tuple[np.ndarray, ...]] | None = None
        config = engine.config

        server.gui.configure_theme(titlebar_content=assets.titlebar(), control_width="large",
                                   brand_color=(214, 118, 34), show_share_button=False)
        server.gui.main_panel.dock_right()
        server.scene.set_up_direction("+z")
        server.initial_camera.position = CAMERA_POSITION
        server.initial_camera.look_at = CAMERA_LOOK_AT
        gui = server.gui
        tabs = gui.add_tab_group()
        with tabs.add_tab("Run", viser.Icon.PLAYER_PLAY):
            self._build_run(gui)
        with tabs.add_tab("Settings", viser.Icon.ADJUSTMENTS):
            self.settings = SettingsPanel(gui, config, self._propose, engine.pending_config,
                                          self._notify)
            gui.add_button("Paper defaults", hint="Table 1 and 2 values; segments and seed "
                           "at the next Reset").on_click(self._paper_defaults)
        with tabs.add_tab("Playback", viser.Icon.MOVIE):
            self._build_playback(gui)
        with tabs.add_tab("Files", viser.Icon.FILES):
            self._build_files(gui)

        self.scene = CreatureScene(server.scene, config.body, atomic=server.atomic)
        self.playback = Playback(self.scene, self._on_tick, self._connections)
        engine.subscribe(self._on_event)
        self._show_history(engine.snapshot()["history"])
        self._on_status(engine.status)
        self.playback.start()
        self._refresh_playback()

    # --- run control and status ----------------------------------------------------------
    def _build_run(self, gui: viser.GuiApi) -> None:
        gui.add_markdown(assets.text("about.md"))
        self.status_md = gui.add_markdown("")
        self.progress = gui.add_progress_bar(0.0, animated=False)
        row = gui.add_button_group("Run", ("Start", "Pause", "Resume", "Step"))
        row.on_click(lambda e: {"Start": self.engine.start, "Pause": self.engine.pause,
                                "Resume": self.engine.resume, "Step": self.engine.step}
                     [e.target.value]())
        gui.add_button("Reset (same seed)", hint="New population from the same seed; applies "
                       "pending segments/seed").on_click(lambda _: self.engine.reset())
        gui.add_button("Reset (new seed)", hint="New population from seed + 1").on_click(
            lambda _: self.engine.reset(self.engine.pending_config().ga.seed + 1))
        self.fitness_plot = gui.add_uplot(
            self._fitness_data([]),
            (up.Series(label="generation"),
             up.Series(label="best", stroke="#d6761f", width=2),
             up.Series(label="mean", stroke="#3b82c4", width=1.5),
             up.Series(label="worst", stroke="#9aa0a6", width=1),
             up.Series(label="best distance", stroke="#2f9e44", width=1.5,
                       scale="d")),
            title="Fitness per generation", height=240,
            scales={"x": _scale(np.zeros(0), pad=0.0, least=2.0), "y": _scale(), "d": _scale()},
            axes=(up.Axis(label="generation"), up.Axis(label="fitness"),
                  up.Axis(scale="d", side=1, label="distance", grid={"show": False})))

    @staticmethod
    def _fitness_data(history: list[GenerationStats]) -> tuple[np.ndarray, ...]:
        def col(name: str) -> np.ndarray:
            values = np.array([getattr(h, name) for h in history], dtype=float)
            return np.where(np.isfinite(values), values, np.nan)

        return (col("generation"), col("best_fitness"), col("mean_fitness"),
                col("worst_fitness"), col("best_distance"))

    def _show_history(self, history: list[GenerationStats]) -> None:
        data = self._fitness_data(history)
        # viser's uPlot does not re-fit auto scales after its data grows from empty, so the
        # ranges are sent explicitly with the data.
        scales = {"x": _scale(data[0], pad=0.0, least=2.0), "y": _scale(*data[1:4]),
                  "d": _scale(data[4])}
        if scales != self.fitness_plot.scales:
            self.fitness_plot.scales = scales
        self.fitness_plot.data = data

    def _on_status(self, s: Status) -> None:
        # Progress arrives per chunk: redraw at most every STATUS_EVERY seconds unless the
        # generation or state changed, so slow clients are not flooded.
        now = time.monotonic()
        key = replace(s, done=0, asked=0, evals_per_s=0.0, eta_seconds=None)
        if key == self._status_key and now - self._status_at < STATUS_EVERY:
            return
        self._status_key, self._status_at = key, now
        best = "-" if s.best_fitness is None else f"{s.best_fitness:.3f}"
        dist = "-" if s.best_distance is None else f"{s.best_distance:.2f}"
        eta = "" if s.eta_seconds is None else f" · ETA {_duration(s.eta_seconds)}"
        pending = "" if not s.pending else "  \nPending until Reset: " + ", ".join(
            f"{k} = {v}" for k, v in s.pending.items())
        self.status_md.content = (
            f"**{s.state}** · generation **{s.generation} / {s.generations}**  \n"
            f"best fitness **{best}** · distance **{dist}**  \n"
            f"{s.evals_per_s:.0f} evaluations/s{eta}  \nrun: `{s.run}`{pending}")
        self.progress.value = 100.0 * s.done / s.asked if s.asked else 0.0

    # --- settings ------------------------------------------------------------------------
    def _propose(self, key: str, value: Any) -> None:
        self.engine.propose(key, value)

    def _paper_defaults(self, event: viser.GuiEvent) -> None:
        self.engine.load_config(LabConfig())
        self.settings.show(LabConfig())
        self._notify(event.client, "Paper defaults", "Table 1 and Table 2 values from the next "
                     "generation; segments and seed at the next Reset.", ok=True)

    # --- playback ------------------------------------------------------------------------
    def _build_playback(self, gui: viser.GuiApi) -> None:
        self.show_mode = gui.add_dropdown("Show", SHOW_MODES, initial_value=SHOW_MODES[0])
        self.show_generation = gui.add_number("Generation", 1, min=1, step=1,
                                              hint="For 'best of a generation'")
        self.show_k = gui.add_number("Top K", 4, min=2, max=8, step=1,
                                     hint="Lanes for 'top K of the current generation'")
        self.playing = gui.add_checkbox("Play", True)
        self.speed = gui.add_dropdown("Speed", SPEEDS, initial_value="1x")
        self.length = gui.add_dropdown("Replay length", LENGTHS, initial_value="20 s")
        self.scrubber = gui.add_slider("Time (s)", 0.0, 20.0, 0.05, 0.0)
        self.follow = gui.add_checkbox("Camera follows", True)
        self.playback_md = gui.add_markdown("")
        self.cpg_plot = gui.add_uplot(
            (np.zeros(0), np.zeros(0)), (up.Series(label="t"), up.Series(label="Output")),
            title="CPG outputs (eq. 5) of the shown creature", height=220)

        # Values from a client are checked here, at the edge: a modified client can send
        # anything, and a bad value is refused (and reverted) instead of reaching the clock.
        checks = [(self.show_mode, lambda v: v in SHOW_MODES),
                  (self.show_generation, lambda v: _whole(v, 1, 10**6)),
                  (self.show_k, lambda v: _whole(v, 2, 8)),
                  (self.length, lambda v: v in LENGTHS), (self.speed, lambda v: v in SPEEDS),
                  (self.scrubber, lambda v: _number(v, 0.0, 60.0)),
                  (self.playing, lambda v: isinstance(v, bool)),
                  (self.follow, lambda v: isinstance(v, bool))]
        for handle, ok in checks:
            handle.on_update(self._playback_control(handle, ok))

    def _playback_control(self, handle: Any, ok: Any) -> Any:
        last_good = [handle.value]

        def changed(event: viser.GuiEvent) -> None:
            if event.client_id is None:  # our own assignment, not a client's
                return
            if not ok(handle.value):
                self._notify(event.client, "Value refused", f"{handle.label}: {handle.value!r}")
                handle.value = last_good[0]
                return
            last_good[0] = handle.value
            if handle is self.speed:
                self.playback.speed = float(handle.value.rstrip("x"))
            elif handle is self.playing:
                self.playback.playing = handle.value
            elif handle is self.follow:
                self.playback.follow = handle.value
            elif handle is self.scrubber:
                self.playback.seek(handle.value)
            else:  # what to show, or for how long: re-simulate
                self._refresh_playback()

        return changed

    def _seconds(self) -> float:
        return float(self.length.value.split()[0])

    def _refresh_playback(self) -> None:
        """Re-simulate what the Show controls ask for, off the UI threads; latest wins."""
        with self._record_lock:
            self._record_ticket += 1
            ticket = self._record_ticket
        self._recorder.submit(self._record, ticket)

    def _chosen(self) -> tuple[list[Genome], LabConfig, list[str]] | None:
        snap = self.engine.snapshot()
        ev, mode = self.engine.evolution, self.show_mode.value
        if mode == SHOW_MODES[0] and snap["best"] is not None:
            genome, config = snap["best"]
            return [genome], config, ["best so far"]
        if mode == SHOW_MODES[1] and ev.generation_bests:
            g = int(np.clip(self.show_generation.value, 1, len(ev.generation_bests)))
            return [ev.generation_bests[g - 1]], snap["config"], [f"best of generation {g}"]
        if mode == SHOW_MODES[2] and ev.generation:
            k = int(np.clip(self.show_k.value, 2, 8))
            genomes = [Genome(w, s) for w, s in zip(ev.ga.weights[:k], ev.ga.states[:k])]
            return genomes, snap["config"], [f"rank {i + 1}" for i in range(len(genomes))]
        if mode == SHOW_MODES[3] and self._uploaded is not None:
            genome, config = self._uploaded
            return [genome], config, ["uploaded genome"]
        return None

    def _record(self, ticket: int) -> None:
        try:
            chosen = self._chosen()
            if chosen is None:
                self.playback_md.content = "_Nothing to show yet: start the run._"
                return
            genomes, config, labels = chosen
            rec = self._simulator.submit(record, genomes, config, self._seconds(),
                                         labels).result()
            if ticket != self._record_ticket:
                return  # a newer request is on its way
            self._cpg_cache = None
            self.scrubber.max = rec.seconds
            self.playback.show(rec)
            lines = [f"**{label}**: fitness {f:.3f}, distance " + ", ".join(
                f"{d:.1f} @ {t:g} s" for t, d in sorted(dist.items()))
                for label, f, dist in zip(rec.labels, rec.fitness, rec.distances)]
            self.playback_md.content = "  \n".join(lines)
        except Exception:  # never let playback take the page down
            log.exception("playback recording failed")

    def _on_tick(self, t: float, rec: Recording) -> None:
        """Called by the playback clock after each frame."""
        now = time.monotonic()
        if now - self._last_cursor < CURSOR_EVERY:
            return
        self._last_cursor = now
        if abs(self.scrubber.value - t) > 1e-9:
            self.scrubber.value = round(t, 2)
        self.cpg_plot.data = self._cpg_data(rec, t)

    def _cpg_data(self, rec: Recording, t: float) -> tuple[np.ndarray, ...]:
        """Outputs downsampled to about 300 points, plus a cursor band at time t."""
        if self._cpg_cache is None or self._cpg_cache[0] != id(rec):
            every = max(1, len(rec.outputs) // 300)
            x = np.arange(0, len(rec.outputs), every) * rec.dt
            ys = tuple(rec.outputs[::every, j].copy() for j in range(rec.outputs.shape[1]))
            self._cpg_cache = (id(rec), x, ys)
            self.cpg_plot.series = (up.Series(label="t (s)"),) + tuple(
                up.Series(label=f"joint {j}", stroke=_joint_colour(j), width=1.2)
                for j in range(len(ys))) + (up.Series(label="now", stroke="#e03131",
                                                      fill="rgba(224,49,49,0.35)", scale="c",
                                                      width=0),)
            self.cpg_plot.scales = {"x": _scale(x, pad=0.0), "y": _scale(*ys),
                                    "c": up.Scale(auto=False, range=(0.0, 1.0))}
        _, x, ys = self._cpg_cache
        # A narrow plateau at t: steep enough to read as a vertical cursor line.
        cursor = np.zeros(len(x))
        i = int(np.clip(np.searchsorted(x, t), 1, max(1, len(x) - 1)))
        cursor[i - 1:i + 1] = 1.0
        return (x, *ys, cursor)

    # --- files ---------------------------------------------------------------------------
    def _build_files(self, gui: viser.GuiApi) -> None:
        gui.add_markdown("Everything here is also in the run directory.")
        gui.add_button("Download best genome", icon=viser.Icon.DNA).on_click(self._dl_genome)
        gui.add_button("Download history CSV", icon=viser.Icon.CHART_LINE).on_click(
            self._dl_history)
        gui.add_button("Download config YAML", icon=viser.Icon.SETTINGS).on_click(
            self._dl_config)
        gui.add_button("Export playback HTML", icon=viser.Icon.MOVIE).on_click(self._dl_html)
        up_genome = gui.add_upload_button("Upload genome", icon=viser.Icon.UPLOAD,
                                          hint="A genome YAML to replay (under its own config)")
        up_config = gui.add_upload_button("Upload config", icon=viser.Icon.UPLOAD,
                                          hint="A config YAML to load into the settings")
        up_genome.on_upload(lambda e: self._upload_genome(e.client, up_genome.value))
        up_config.on_upload(lambda e: self._upload_config(e.client, up_config.value))

    def _send(self, client: viser.ClientHandle | None, name: str, content: bytes) -> None:
        if client is not None:
            client.send_file_download(name, content, save_immediately=True)

    def _dl_genome(self, event: viser.GuiEvent) -> None:
        text = self.engine.best_yaml()
        if text is None:
            self._notify(event.client, "No genome yet", "Run at least one generation first.")
            return
        self._send(event.client, "best.yaml", text.encode())

    def _dl_history(self, event: viser.GuiEvent) -> None:
        self._send(event.client, "history.csv",
                   history_csv(self.engine.snapshot()["history"]).encode())

    def _dl_config(self, event: viser.GuiEvent) -> None:
        self._send(event.client, "config.yaml", self.engine.pending_config().to_yaml().encode())

    def _dl_html(self, event: viser.GuiEvent) -> None:
        rec = self.playback.recording
        if rec is None:
            self._notify(event.client, "Nothing to export", "Start the run first.")
            return
        note = self._notify(event.client, "Exporting", "Rendering the playback...",
                            loading=True)
        try:
            html = playback_html(rec)
        finally:
            if note is not None:
                note.remove()
        self._send(event.client, "creepture-playback.html", html.encode())

    def _upload_genome(self, client: viser.ClientHandle | None, file: Any) -> None:
        try:
            saved = SavedGenome.from_yaml(file.content)
        except CreeptureError as exc:
            self._notify(client, f"Upload refused: {file.name}", str(exc))
            return
        self._uploaded = (saved.genome, saved.config)
        self.show_mode.value = SHOW_MODES[3]
        self._refresh_playback()
        self._notify(client, "Genome loaded", f"Replaying {file.name} "
                     f"({saved.genome.segments} segments) under its own config.", ok=True)

    def _upload_config(self, client: viser.ClientHandle | None, file: Any) -> None:
        try:
            config = LabConfig.from_yaml(file.content)
        except CreeptureError as exc:
            self._notify(client, f"Upload refused: {file.name}", str(exc))
            return
        self.engine.load_config(config)
        self.settings.show(config)
        self._notify(client, "Config loaded", f"{file.name}: from the next generation; "
                     "segments and seed at the next Reset.", ok=True)

    # --- engine events -------------------------------------------------------------------
    def _on_event(self, event: str, payload: Any) -> None:
        if event == "status":
            self._on_status(payload)
        elif event == "generation":
            self._show_history(self.engine.snapshot()["history"])
            if self.show_mode.value == SHOW_MODES[2]:
                self._refresh_playback()
        elif event == "best" and self.show_mode.value == SHOW_MODES[0]:
            self._refresh_playback()
        elif event == "reset":
            self._show_history([])
            self.settings.show(self.engine.pending_config())
            self._refresh_playback()
        elif event == "error":
            self._notify(None, "Run stopped", payload, everyone=True)

    def _notify(self, client: viser.ClientHandle | None, title: str, body: str,
                ok: bool = False, loading: bool = False, everyone: bool = False) -> Any:
        """Tell one client (None: a connection viser has not registered yet, so nobody),
        or ``everyone``."""
        targets = list(self.server.get_clients().values()) if everyone else \
            [client] if client is not None else []
        handle = None
        for c in targets:
            handle = c.add_notification(title, body, loading=loading,
                                        auto_close_seconds=None if loading else 6.0,
                                        color="green" if ok else ("blue" if loading else "red"))
        return handle

    def _connections(self) -> int:
        """Open WebSocket connections, registered as clients or not (viser keeps them in
        its websocket server; fall back to the registered clients)."""
        states = getattr(getattr(self.server, "_websock_server", None), "_client_state_from_id",
                         None)
        return len(states) if isinstance(states, dict) else len(self.server.get_clients())

    def close(self) -> None:
        self.playback.stop()
        self._recorder.shutdown(wait=False, cancel_futures=True)
        self._simulator.shutdown(wait=False, cancel_futures=True)


def _scale(*columns: np.ndarray, pad: float = 0.06, least: float = 1.0) -> up.Scale:
    """A fixed uPlot scale spanning the finite values of ``columns``, padded."""
    values = np.concatenate([c[np.isfinite(c)] for c in columns]) if columns else np.zeros(0)
    lo, hi = (float(values.min()), float(values.max())) if values.size else (0.0, 1.0)
    if hi - lo < least:
        mid = (lo + hi) / 2 if pad else lo
        lo, hi = (mid - least / 2, mid + least / 2) if pad else (lo, lo + least)
    margin = (hi - lo) * pad
    lo, hi = lo - margin, hi + margin
    if pad:  # snap outwards to a round step, so the range (and the chart) changes rarely
        step = 10 ** np.floor(np.log10(hi - lo)) / 2
        lo, hi = np.floor(lo / step) * step, np.ceil(hi / step) * step
    return up.Scale(time=False, auto=False, range=(float(lo), float(hi)))


def _number(value: Any, lo: float, hi: float) -> bool:
    return not isinstance(value, bool) and isinstance(value, (int, float)) and \
        math.isfinite(value) and lo <= value <= hi


def _whole(value: Any, lo: int, hi: int) -> bool:
    return _number(value, lo, hi) and float(value).is_integer()


def _duration(seconds: float) -> str:
    seconds = int(round(seconds))
    return f"{seconds // 60} min {seconds % 60:02d} s" if seconds >= 60 else f"{seconds} s"


def _joint_colour(j: int) -> str:
    palette = ("#d6761f", "#3b82c4", "#2f9e44", "#ae3ec9", "#f59f00", "#0ca678", "#e8590c",
               "#5c7cfa")
    return palette[j % len(palette)]
