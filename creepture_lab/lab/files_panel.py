"""The Files tab: the best genome (the run's, or the best of any stretch of its settings,
so a change that lowers fitness loses nothing), the history, the config, the playback as a
page that plays from disk and the shown creature's gait as a GIF, to download; a genome to
replay or a config to load, to upload. Uploads are parsed in memory and never written
anywhere."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import viser

from .. import (
    CreeptureError,
    LabConfig,
    LabRunner,
    SavedGenome,
    StretchSummary,
    history_csv,
    jitter_spread,
    render_gif,
)
from .common import Notify, put
from .export import playback_html
from .playback import Recording
from .playback_panel import PlaybackPanel
from .settings_panel import SettingsPanel

GIF_SECONDS, GIF_SPEED = 12.0, 2.0  # the animation: the first 12 s at twice real time
JITTER, REPEATS, JITTER_SECONDS = 1e-9, 20, 60.0  # replay's --jitter defaults, docs/numerics.md
RUN_BEST = "the run (best.yaml)"


def stretch_option(s: StretchSummary) -> str:
    """E.g. 'stretch 2, g82-150: 38.12' (the generations it ran, its best's fitness)."""
    return f"stretch {s.stretch}, g{s.first}-{s.last}: {s.fitness:.2f}"


class FilesPanel:
    def __init__(self, gui: viser.GuiApi, engine: LabRunner, playback: PlaybackPanel,
                 settings: SettingsPanel, notify: Notify) -> None:
        self.engine, self.playback, self.settings, self._notify = \
            engine, playback, settings, notify
        gui.add_markdown("Everything here is also in the run directory.")
        self.best_of = gui.add_dropdown("Best of", (RUN_BEST,), initial_value=RUN_BEST,
                                        hint="The run's best genome, or the best of one "
                                        "stretch of its settings (each change of settings "
                                        "starts the next; bests/ in the run directory)")
        self.bests = gui.add_markdown("")
        gui.add_button("Download best genome", icon=viser.Icon.DNA).on_click(self._genome)
        gui.add_button("Show it in the playback", icon=viser.Icon.PLAYER_PLAY).on_click(
            self._show)
        gui.add_button("Download history CSV", icon=viser.Icon.CHART_LINE).on_click(
            self._history)
        gui.add_button("Download config YAML", icon=viser.Icon.SETTINGS).on_click(
            self._config)
        gui.add_button("Export playback HTML", icon=viser.Icon.MOVIE).on_click(self._html)
        gui.add_button("Download animation (GIF)", icon=viser.Icon.GIF,
                       hint="The creature shown in playback (the first lane): its first "
                       f"{GIF_SECONDS:g} s at {GIF_SPEED:g}x").on_click(self._gif)
        gui.add_button("Jitter the shown creature", icon=viser.Icon.WAVE_SINE,
                       hint=f"Replay the creature shown in playback (the first lane) "
                       f"{REPEATS} times with its initial states moved by up to {JITTER:g}: "
                       f"how far its distances at {JITTER_SECONDS:g} s spread says how much "
                       "the gait hinges on the last bits of its start").on_click(self._jitter)
        self.spread = gui.add_markdown("")
        up_genome = gui.add_upload_button("Upload genome", icon=viser.Icon.UPLOAD,
                                          hint="A genome YAML to replay (under its own config)")
        up_config = gui.add_upload_button("Upload config", icon=viser.Icon.UPLOAD,
                                          hint="A config YAML to load into the settings")
        up_genome.on_upload(lambda e: self._upload_genome(e.client, up_genome.value))
        up_config.on_upload(lambda e: self._upload_config(e.client, up_config.value))

    @staticmethod
    def _send(client: viser.ClientHandle | None, name: str, content: bytes) -> None:
        if client is not None:
            client.send_file_download(name, content, save_immediately=True)

    def _chosen(self) -> int | None:
        """The stretch chosen in "Best of" (None: the run's best)."""
        value = str(self.best_of.value)
        if value.startswith("stretch "):
            return int(value.split(",")[0].split()[1])
        return None

    def _best_text(self, event: viser.GuiEvent) -> tuple[str, str] | None:
        stretch = self._chosen()
        text = self.engine.best_yaml(stretch)
        if text is None:
            self._notify(event.client, "No genome yet", "Run at least one generation first.")
            return None
        return ("best.yaml" if stretch is None else f"best-stretch-{stretch}.yaml"), text

    def _genome(self, event: viser.GuiEvent) -> None:
        best = self._best_text(event)
        if best is not None:
            self._send(event.client, best[0], best[1].encode())

    def _show(self, event: viser.GuiEvent) -> None:
        best = self._best_text(event)
        if best is not None:
            saved = SavedGenome.from_yaml(best[1])
            stretch = saved.result.get("stretch", 1)
            self.playback.show_genome(saved.genome, saved.config,
                                      f"best of stretch {stretch:g}")

    def _list_stretches(self) -> None:
        stretches = self.engine.snapshot().stretches
        options = (RUN_BEST, *(stretch_option(s) for s in stretches)) \
            if len(stretches) > 1 else (RUN_BEST,)
        lines = "".join(f"\n- stretch {s.stretch} (generations {s.first}-{s.last}): "
                        f"**{s.fitness:.2f}**, distance {s.distance:.2f}" for s in stretches)
        content = "" if len(stretches) < 2 else \
            f"The best of each stretch of settings (best.yaml: the fittest):{lines}"
        if self.bests.content != content:
            self.bests.content = content
        if tuple(self.best_of.options) != options:
            keep = self._chosen()
            self.best_of.options = options
            put(self.best_of, next((o for o in options if keep is not None and
                                    o.startswith(f"stretch {keep},")), RUN_BEST))

    def _history(self, event: viser.GuiEvent) -> None:
        self._send(event.client, "history.csv",
                   history_csv(self.engine.snapshot().history).encode())

    def _config(self, event: viser.GuiEvent) -> None:
        self._send(event.client, "config.yaml", self.engine.pending_config().to_yaml().encode())

    def _export(self, event: viser.GuiEvent, name: str, doing: str,
                make: Callable[[Recording], bytes]) -> None:
        """Make a file of the shown recording (a notification while it is made), and send it."""
        rec = self.playback.playback.recording
        if rec is None:
            self._notify(event.client, "Nothing to export", "Start the run first.")
            return
        note = self._notify(event.client, "Exporting", doing, loading=True)
        try:
            content = make(rec)
        finally:
            if note is not None:
                note.remove()
        self._send(event.client, name, content)

    def _html(self, event: viser.GuiEvent) -> None:
        self._export(event, "creepture-playback.html", "Rendering the playback...",
                     lambda rec: playback_html(rec).encode())

    def _gif(self, event: viser.GuiEvent) -> None:
        # the recording's own poses: nothing is simulated again
        self._export(event, "creepture-gait.gif", "Drawing the animation...",
                     lambda rec: render_gif(rec.genome, rec.config,
                                            seconds=min(GIF_SECONDS, rec.seconds),
                                            speed=GIF_SPEED, poses=rec.frames[0]))

    def _jitter(self, event: viser.GuiEvent) -> None:
        """The spread of the shown creature's distance under jitters of its start."""
        rec = self.playback.playback.recording
        if rec is None:
            self._notify(event.client, "Nothing shown", "Start the run first.")
            return
        note = self._notify(event.client, "Jittering", f"{REPEATS} replays of "
                            f"{JITTER_SECONDS:g} s...", loading=True)
        try:
            spread = jitter_spread(rec.genome, rec.config, JITTER, REPEATS, (JITTER_SECONDS,))[0]
        finally:
            if note is not None:
                note.remove()
        self.spread.content = (f"**{rec.labels[0]}**, {REPEATS} replays jittered by up to "
                               f"{JITTER:g}: {spread.describe()}")

    def _upload_genome(self, client: viser.ClientHandle | None, file: Any) -> None:
        try:
            saved = SavedGenome.from_yaml(file.content)
        except CreeptureError as exc:
            self._notify(client, f"Upload refused: {file.name}", str(exc))
            return
        self.playback.show_genome(saved.genome, saved.config, "uploaded genome")
        self._notify(client, "Genome loaded", f"Replaying {file.name} "
                     f"({saved.genome.segments} segments) under its own config.", ok=True)

    def _upload_config(self, client: viser.ClientHandle | None, file: Any) -> None:
        try:
            config = LabConfig.from_yaml(file.content)
        except CreeptureError as exc:
            self._notify(client, f"Upload refused: {file.name}", str(exc))
            return
        self.engine.load_config(config)
        self.settings.show(self.engine.pending_config())
        self._notify(client, "Config loaded", f"{file.name}: from the next generation; "
                     "segments, engine, terrain and seed at the next Reset.", ok=True)

    def on_event(self, event: str, payload: Any) -> None:
        if event in ("generation", "changes", "reset"):
            self._list_stretches()
