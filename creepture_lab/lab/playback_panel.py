"""The Playback tab: what the 3D view shows (the best so far, a generation's best, the top K in
lanes, the whole population in a grid, one genome in both engines side by side, a chosen
genome), the clock's controls, and the shown creature's gait: CPG outputs (eq. 5), a
footfall diagram, joint angles and its CPG network. Cursors follow playback.

Re-simulations run in a process of their own, so physics never holds this process's GIL:
the page and the playback clock do not stutter.
"""

from __future__ import annotations

import logging
import queue
import threading
import time
from typing import Any

import numpy as np
import viser
import viser.uplot as up

from .. import (
    ENGINES,
    ConfigError,
    CreeptureError,
    Genome,
    LabConfig,
    LabRunner,
    check_engine,
    stop_pool,
    worker_pool,
)
from . import gait, place
from .commit import committed
from .common import (
    CURSOR_SCALE,
    PADDING,
    Notify,
    axis,
    colour,
    cursor_band,
    cursor_series,
    guarded,
    number_in,
    put,
    scale,
    whole_in,
)
from .playback import FPS, MAX_FPS, Playback, Recording, record
from .scene import CAMERA_LOOK_AT, CAMERA_POSITION, CreatureScene

log = logging.getLogger(__name__)

SHOW_MODES = ("best so far", "best of a generation", "top K of the current generation",
              "the whole population", "both engines side by side", "chosen genome")
SPEEDS = ("0.25x", "0.5x", "1x", "2x", "4x", "8x")
LENGTHS = ("20 s", "40 s", "60 s", "120 s")
CURSOR_EVERY = 0.25   # s of wall time between cursor updates with one viewer
CURSOR_PER_VIEWER = 0.05  # ... and this much more per open connection
POPULATION_SECONDS = 15.0  # length of a whole-population recording
POPULATION_EVERY = 15.0    # s of wall time between re-recordings of the population: each
                           # simulates every member, which the GA's cores would feel
# uPlot picks the first of these steps whose ticks are ``space`` px apart (its own list has
# fractions): whole seconds on the time axes, whole circles on the footfall's rows.
SECOND_STEPS = (1.0, 2.0, 5.0, 10.0, 15.0, 20.0, 30.0, 60.0)
CIRCLE_STEPS = (1.0, 2.0, 3.0, 4.0, 5.0, 10.0)


def time_axis() -> up.Axis:
    return up.Axis(label="t (s)", size=36, incrs=SECOND_STEPS, space=40)


def circle_axis() -> up.Axis:
    return up.Axis(label="circle (tail first)", size=50, incrs=CIRCLE_STEPS, space=14)


def joint_series(j: int) -> up.Series:
    """Joint j's line, numbered from 1 as body.damage counts (joint 1: the tail's left)."""
    return up.Series(label=f"joint {j + 1}", stroke=colour(j), width=1.2)


def recentre(camera: viser.CameraHandle) -> None:
    """Aim a camera at where the followed creature is kept, from the same angle and distance
    (the user may have orbited it away while the camera did not follow)."""
    offset = np.asarray(camera.position) - np.asarray(camera.look_at)
    camera.position = np.asarray(CAMERA_LOOK_AT) + offset
    camera.look_at = CAMERA_LOOK_AT  # after the position: keeps it


def footfall_series(j: int) -> up.Series:
    """Circle j's bars as dense square points: uPlot breaks a line only at null, which a
    Float64Array cannot hold, so a line would bridge the NaN gaps; points skip them."""
    return up.Series(label=f"circle {j + 1}", stroke="rgba(0,0,0,0)", width=0,
                     points=up.Series_Points(show=True, size=8, width=0, fill=colour(j),
                                             stroke=colour(j)))


class PlaybackPanel:
    def __init__(self, gui: viser.GuiApi, scene: CreatureScene, engine: LabRunner,
                 notify: Notify, connections: Any, clients: Any, fps: float = FPS,
                 initial_camera: Any = None) -> None:
        self.engine, self._notify, self._connections = engine, notify, connections
        self._server_clients, self._initial_camera = clients, initial_camera
        self._chosen: list[tuple[Genome, LabConfig, str]] | None = None
        self._damage = ""  # body.damage applied to what playback shows
        # One daemon thread records (a pool's threads would hold the process's exit).
        self._requests: queue.SimpleQueue[int | None] = queue.SimpleQueue()
        self._recorder = threading.Thread(target=self._record_requests, daemon=True,
                                          name="creepture-record")
        self._recorder.start()
        self._simulator = worker_pool(1)
        self._ticket = 0
        self._ticket_lock = threading.Lock()
        self._last_cursor = 0.0
        self._charts_for: int | None = None
        self._population_at = -1e9
        self._grid_view = False
        self._closing = False
        self._population_timer: threading.Timer | None = None
        self.on_recording: list[Any] = []  # callbacks(recording) for other panels

        self.show_mode = gui.add_dropdown("Show", SHOW_MODES, initial_value=SHOW_MODES[0])
        # typed numbers applied whole, on Enter or leaving the box (commit.py)
        self.shown = {"Generation": 1, "Top K": 4}
        self.show_generation = self._number(gui, "Generation", 1, 10**6,
                                            "For 'best of a generation'")
        self.show_k = self._number(gui, "Top K", 2, 8,
                                   "Lanes for 'top K of the current generation'")
        self.playing = gui.add_checkbox("Play", True)
        self.speed = gui.add_dropdown("Speed", SPEEDS, initial_value="1x")
        self.length = gui.add_dropdown("Replay length", LENGTHS, initial_value="20 s")
        self.damage = gui.add_text(
            "Damage", "", hint="Break the shown creature and watch: dead:J (a motor gives no "
            "torque), stuck:J or stuck:J@DEG (a joint seized), lost:S (a segment's motors), "
            "comma-separated, from 1 (joint 1 is the tail's left); empty: whole. Playback "
            "only: the run goes on undamaged.")
        gui.add_button("Apply damage", icon=viser.Icon.BANDAGE,
                       hint="Replay the shown creature on the body the Damage field names"
                       ).on_click(lambda e: self._damage_changed(e.client))
        self.scrubber = gui.add_slider("Time (s)", 0.0, 20.0, 0.05, 0.0)
        self.follow = gui.add_checkbox("Camera follows", True)
        self.fps = gui.add_slider("Frame rate cap", 5, MAX_FPS, 5, int(fps),
                                  hint="Frames a second sent to each page: each is one more "
                                  "frame every open page renders, on the GA's cores")
        self.info = gui.add_markdown("")
        self._add_gait_charts(gui)

        self._guard_controls(notify)
        self.playback = Playback(scene, self._on_tick, connections, fps=float(self.fps.value))
        self.playback.start()
        self.refresh()

    def _add_gait_charts(self, gui: viser.GuiApi) -> None:
        """The shown creature's CPG outputs, footfall, joint angles and network, hidden
        (a hint in their place) until there is a gait to chart."""
        self.gait_hint = gui.add_markdown("_The shown creature's gait is charted here once it "
                                          "plays._")
        self.cpg_plot = gui.add_uplot(
            (np.zeros(0), np.zeros(0)), (up.Series(label="t"), up.Series(label="Output")),
            title="CPG outputs (eq. 5) of the shown creature", height=200, padding=PADDING,
            axes=(time_axis(), axis("rad/s", size=70)))
        self.footfall_plot = gui.add_uplot(
            (np.zeros(0), np.zeros(0)), (up.Series(label="t"), up.Series(label="circle")),
            title="Footfall: where each circle touches the ground", height=200, padding=PADDING,
            axes=(time_axis(), circle_axis()))
        self.angle_plot = gui.add_uplot(
            (np.zeros(0), np.zeros(0)), (up.Series(label="t"), up.Series(label="angle")),
            title="Joint angles (circle - beam)", height=200, padding=PADDING,
            axes=(time_axis(), axis("degrees", size=56)))
        self.network = gui.add_html("")
        self._gait: tuple[Any, ...] = (self.cpg_plot, self.footfall_plot, self.angle_plot,
                                        self.network)
        for part in self._gait:  # until there is a gait to chart
            part.visible = False

    # --- controls ----------------------------------------------------------------------
    def _guard_controls(self, notify: Notify) -> None:
        """Each control applied live, with what a client may send it (anything else is
        refused and reverted)."""
        checks = [(self.show_mode, lambda v: v in SHOW_MODES),
                  (self.length, lambda v: v in LENGTHS), (self.speed, lambda v: v in SPEEDS),
                  (self.scrubber, lambda v: number_in(v, 0.0, 300.0)),
                  (self.playing, lambda v: isinstance(v, bool)),
                  (self.follow, lambda v: isinstance(v, bool)),
                  (self.fps, lambda v: number_in(v, 5, MAX_FPS)),
                  (self.damage, lambda v: isinstance(v, str) and len(v) <= 200)]
        for handle, ok in checks:
            guarded(handle, ok, notify, self._control(handle))

    def _number(self, gui: viser.GuiApi, label: str, lo: int, hi: int, hint: str) -> Any:
        """A whole-number box whose value is applied on commit (then re-simulated)."""
        def apply(draft: Any, _client: viser.ClientHandle | None) -> None:
            if not whole_in(draft, lo, hi):
                raise ConfigError(f"{label} must be a whole number in [{lo}, {hi}]; got "
                                  f"{draft!r}")
            self.shown[label] = int(draft)
            self.refresh()

        return committed(gui, lambda: gui.add_number(label, self.shown[label], min=lo,
                                                     max=hi, step=1, hint=hint),
                         label, apply, lambda: self.shown[label], self._notify).handle

    def _control(self, handle: Any) -> Any:
        def apply(event: viser.GuiEvent) -> None:
            if handle is self.speed:
                self.playback.speed = float(handle.value.rstrip("x"))
            elif handle is self.playing:
                self.playback.playing = handle.value
            elif handle is self.follow:
                self.playback.follow = handle.value
                if handle.value and event.client is not None and not self.playback.scene.grid:
                    recentre(event.client.camera)
            elif handle is self.fps:
                self.playback.fps = float(handle.value)
            elif handle is self.scrubber:
                self.playback.seek(handle.value)
            elif handle is self.damage:
                pass  # applied by its button, not at every keystroke
            else:  # what to show, or for how long: re-simulate
                if handle is self.show_mode and handle.value == SHOW_MODES[4]:
                    try:
                        check_engine(LabConfig().with_value("body.engine", "box2d").body)
                    except CreeptureError as exc:
                        self._notify(event.client, "Box2D is not installed", str(exc))
                self.refresh()
        return apply

    def _damage_changed(self, client: viser.ClientHandle | None) -> None:
        shown = self._chosen[0][1] if self.show_mode.value == SHOW_MODES[5] and self._chosen \
            else self.engine.snapshot().config
        try:
            spec = shown.with_value("body.damage", self.damage.value).body.damage
        except CreeptureError as exc:
            self._notify(client, "Damage refused", str(exc))
            put(self.damage, self._damage)
            return
        self._damage = spec
        if spec != self.damage.value:
            put(self.damage, spec)  # as read: "dead:2,stuck:3@30"
        self.refresh()

    def _damaged(self, items: list[tuple[Genome, LabConfig, str]]
                 ) -> list[tuple[Genome, LabConfig, str]]:
        """The items on the damaged body (those the spec fits; others as they are)."""
        if not self._damage:
            return items
        out = []
        for genome, config, label in items:
            try:
                config = config.with_value("body.damage", self._damage)
                label = f"{label} · {self._damage}"
            except CreeptureError:
                pass
            out.append((genome, config, label))
        return out

    def seconds(self) -> float:
        return float(self.length.value.split()[0])

    def show_genome(self, genome: Genome, config: LabConfig, label: str) -> None:
        """Show one genome (an upload, a run's best, a member) under its own config."""
        self.show_genomes([(genome, config, label)])

    def show_genomes(self, items: list[tuple[Genome, LabConfig, str]]) -> None:
        """Show genomes side by side, in lanes (two cells of a map, to compare)."""
        self._chosen = list(items)
        if self.show_mode.value != SHOW_MODES[5]:
            put(self.show_mode, SHOW_MODES[5])
        self.refresh()

    def show_population(self) -> None:
        # Follow is left as the user set it: a grid never follows (the scene knows), and a
        # flag turned off here stayed off when a newer request replaced the grid's.
        if self.show_mode.value != SHOW_MODES[3]:
            put(self.show_mode, SHOW_MODES[3])
        self.refresh()

    # --- recordings ----------------------------------------------------------------------
    def refresh(self) -> None:
        """Re-simulate what the Show controls ask for, off the UI threads; latest wins."""
        with self._ticket_lock:
            self._ticket += 1
            ticket = self._ticket
        self._requests.put(ticket)

    def _record_requests(self) -> None:
        while (ticket := self._requests.get()) is not None:
            if ticket == self._ticket:  # skip requests a newer one has replaced
                self._record(ticket)

    def _items(self) -> tuple[list[tuple[Genome, LabConfig, str]], bool, int] | None:
        snap, mode = self.engine.snapshot(), self.show_mode.value
        pop = snap.population
        if mode == SHOW_MODES[0] and snap.best is not None:
            genome, config = snap.best
            return [(genome, config, "best so far")], False, 0
        if mode == SHOW_MODES[1] and snap.history:
            g = int(np.clip(self.shown["Generation"], 1, len(snap.history)))
            best = self.engine.generation_best(g)
            if best is not None:
                return [(best, snap.config, f"best of generation {g}")], False, 0
        if mode == SHOW_MODES[2] and pop is not None:
            k = int(np.clip(self.shown["Top K"], 2, 8))
            return [(pop.genome(r), snap.config, f"#{r + 1}  {pop.fitness[r]:.1f}")
                    for r in range(min(k, len(pop.fitness)))], False, 0
        if mode == SHOW_MODES[3] and pop is not None:
            return [(pop.genome(r), snap.config,
                     f"{'★ ' if r < pop.elites else ''}#{r + 1}  {pop.fitness[r]:.1f}")
                    for r in range(len(pop.fitness))], True, pop.elites
        if mode == SHOW_MODES[4] and snap.best is not None:
            genome, config = snap.best
            try:
                check_engine(config.with_value("body.engine", "box2d").body)
            except CreeptureError:
                return None
            return [(genome, config.with_value("body.engine", e), e) for e in ENGINES], \
                False, 0
        if mode == SHOW_MODES[5] and self._chosen:
            return list(self._chosen), False, 0
        return None

    def _record(self, ticket: int) -> None:
        try:
            chosen = self._items()
            if chosen is None:
                self.info.content = "_Nothing to show yet: start the run._"
                return
            items, grid, elites = chosen
            items = self._damaged(items)
            seconds = self.seconds() if not grid else min(self.seconds(), POPULATION_SECONDS)
            if grid:
                self._population_at = time.monotonic()
            rec = self._simulator.submit(record, items, seconds, grid, elites).result()
            if ticket != self._ticket or self._closing:
                return  # a newer request is on its way, or the lab is closing
            self.scrubber.max = rec.seconds
            self._charts_for = None  # before show(), whose first frame draws the charts
            self.playback.show(rec)
            self._place_cameras(rec)
            self._show_info(rec)
            self.network.content = gait.network_svg(
                rec.genome, reflexes=gait.reflex_signs(rec.genome, rec.config.cpg))
            for callback in self.on_recording:
                callback(rec)
        except Exception:  # never let playback take the page down
            if not self._closing:
                log.exception("playback recording failed")

    def _place_cameras(self, rec: Recording) -> None:
        """Over the grid for a population, back to the lanes' camera otherwise; for the
        pages open now and those that open later (the initial camera)."""
        if rec.grid == self._grid_view:
            return
        self._grid_view = rec.grid
        if rec.grid:
            spots = self.playback.scene.placement
            width = float(spots.dx.max()) + 50.0
            depth = float(spots.lane_y.max()) + 8.0
            cx, cy, reach = width / 2 - 5.0, depth / 2, max(width, depth)
            look, where = (cx, cy, 0.0), (cx, cy - 0.75 * reach, 0.7 * reach)
            place.fog(self.playback.scene.scene, float(np.hypot(0.75, 0.7) * reach))
        else:
            look, where = CAMERA_LOOK_AT, CAMERA_POSITION
            place.fog(self.playback.scene.scene)
        if self._initial_camera is not None:
            self._initial_camera.position, self._initial_camera.look_at = where, look
        for client in list(self._server_clients().values()):
            try:
                client.camera.position = where  # then look_at: keeps the new position
                client.camera.look_at = look
            except (AssertionError, ValueError):  # a client whose camera is not known yet
                continue

    def _show_info(self, rec: Recording) -> None:
        if rec.grid:
            self.info.content = (f"**The whole population**: {len(rec.labels)} creatures, "
                                 f"coloured by fitness rank (warm = best), the {rec.elites} "
                                 "elites with gold circles. Choose one in the Population tab.")
            return
        lines = [f"**{label}**: fitness {f:.3f}, distance " + ", ".join(
            f"{d:.1f} @ {t:g} s" for t, d in sorted(dist.items()))
            for label, f, dist in zip(rec.labels, rec.fitness, rec.distances)]
        share = gait.contact_fractions(rec.contacts)
        lines.append("ground contact of each circle (tail first): " +
                     ", ".join(f"{100 * s:.0f} %" for s in share))
        self.info.content = "  \n".join(lines)

    # --- charts --------------------------------------------------------------------------
    def _on_tick(self, t: float, rec: Recording) -> None:
        """Called by the playback clock after each frame."""
        now = time.monotonic()
        every = CURSOR_EVERY + CURSOR_PER_VIEWER * max(0, self._connections() - 1)
        if now - self._last_cursor < every:
            return
        self._last_cursor = now
        if abs(self.scrubber.value - t) > 1e-9:
            put(self.scrubber, round(t, 2))
        if rec.grid:
            return
        if self._charts_for != id(rec):
            self._set_up_charts(rec)
            self._charts_for = id(rec)
        for plot, (x, ys) in zip((self.cpg_plot, self.footfall_plot, self.angle_plot),
                                 self._series):
            data: Any = (x, *ys, cursor_band(x, t).astype(np.float32))  # float32: half the bytes
            plot.data = data

    def _set_up_charts(self, rec: Recording) -> None:
        every = max(1, len(rec.outputs) // gait.POINTS)
        x = (np.arange(0, len(rec.outputs), every) * rec.dt).astype(np.float32)
        outputs = [rec.outputs[::every, j].astype(np.float32) for j in range(rec.outputs.shape[1])]
        fx, feet = gait.footfall(rec.contacts, rec.dt)
        ax, angles = gait.angles(rec.joint_angles, rec.dt)
        self._series = [(x, outputs), (fx.astype(np.float32), [f.astype(np.float32) for f in feet]),
                        (ax.astype(np.float32), [a.astype(np.float32) for a in angles])]
        joints = [joint_series(j) for j in range(len(outputs))]
        self.cpg_plot.series = (up.Series(label="t (s)"), *joints, cursor_series())
        self.cpg_plot.scales = {"x": scale(x, pad=0.0), "y": scale(*outputs),
                                "c": CURSOR_SCALE}
        self.footfall_plot.series = (up.Series(label="t (s)"), *(
            footfall_series(j) for j in range(len(feet))), cursor_series())
        self.footfall_plot.scales = {"x": scale(fx, pad=0.0),
                                     "y": up.Scale(auto=False, range=(0.3, len(feet) + 0.7)),
                                     "c": CURSOR_SCALE}
        self.angle_plot.series = (up.Series(label="t (s)"),
                                  *(joint_series(j) for j in range(len(angles))),
                                  cursor_series())
        self.angle_plot.scales = {"x": scale(ax, pad=0.0), "y": scale(*angles),
                                  "c": CURSOR_SCALE}
        if self.gait_hint.visible:
            self.gait_hint.visible = False
            for part in self._gait:
                part.visible = True

    # --- engine events -------------------------------------------------------------------
    def on_event(self, event: str, payload: Any) -> None:
        mode = self.show_mode.value
        if event == "population" and mode == SHOW_MODES[2]:
            self.refresh()
        elif event == "population" and mode == SHOW_MODES[3]:
            wait = self._population_at + POPULATION_EVERY - time.monotonic()
            if wait <= 0:
                self.refresh()
            elif self._population_timer is None or not self._population_timer.is_alive():
                self._population_timer = threading.Timer(wait, self._refresh_population)
                self._population_timer.daemon = True
                self._population_timer.start()
        elif (event == "best" and mode in (SHOW_MODES[0], SHOW_MODES[4])) or event == "reset":
            self.refresh()

    def _refresh_population(self) -> None:
        if self.show_mode.value == SHOW_MODES[3]:
            self.refresh()

    def close(self) -> None:
        self._closing = True
        if self._population_timer is not None:
            self._population_timer.cancel()
        self.playback.stop()
        self._requests.put(None)
        stop_pool(self._simulator)
        # Its last recording must not reach the scene after the server has stopped (viser
        # then warns "Queued a BatchedMeshesMessage on a closed connection" on stderr).
        if self._recorder.is_alive() and self._recorder is not threading.current_thread():
            self._recorder.join(timeout=5.0)
