"""The lab page, assembled from its panels: Run, Settings, Playback, Population, Archive, Runs,
Files.

Each panel is a module that builds its tab, observes the engine's events and sends it
commands; the engine hands out snapshots, so no panel reads the GA's arrays. viser's GUI and
scene are shared by every client, so a new tab or a reload shows the current run, curves and
playback as they are; what differs per browser (the camera sent to a chosen member) goes to
that client only.
"""

from __future__ import annotations

import logging
from typing import Any

import viser

from .. import LabRunner
from . import assets, commit
from .archive_panel import ArchivePanel
from .common import Notifier
from .files_panel import FilesPanel
from .playback import FPS
from .playback_panel import PlaybackPanel
from .population_panel import PopulationPanel
from .relay import EventRelay
from .run_panel import RunPanel
from .runs_panel import RunsPanel
from .scene import CAMERA_LOOK_AT, CAMERA_POSITION, CreatureScene
from .settings_panel import SettingsPanel

log = logging.getLogger(__name__)

PANEL_WIDTH = 384  # px: viser's "large" control width (24 em)


class Lab:
    def __init__(self, server: viser.ViserServer, engine: LabRunner, fps: float = FPS) -> None:
        self.server, self.engine = server, engine
        notify = Notifier(server)
        server.gui.configure_theme(titlebar_content=assets.titlebar(), control_width="large",
                                   brand_color=(214, 118, 34), show_share_button=False)
        commit.install_script(server)  # typed values applied whole (lab/commit.py)
        server.gui.main_panel.dock_right()
        # Said outright: the docked region otherwise sometimes opens at viser's default
        # 320 px (not the theme's 384), and the Run tab's buttons wrap.
        server.gui.main_panel.set_width(PANEL_WIDTH)
        server.scene.set_up_direction("+z")
        server.initial_camera.position = CAMERA_POSITION
        server.initial_camera.look_at = CAMERA_LOOK_AT
        self.scene = CreatureScene(server.scene, engine.pending_config(),
                                   atomic=server.atomic)
        gui = server.gui
        tabs = gui.add_tab_group()
        with tabs.add_tab("Run", viser.Icon.PLAYER_PLAY):
            self.run = RunPanel(gui, engine, notify)
        with tabs.add_tab("Settings", viser.Icon.ADJUSTMENTS):
            self.settings = SettingsPanel(gui, engine, notify)
        with tabs.add_tab("Playback", viser.Icon.MOVIE):
            self.playback = PlaybackPanel(gui, self.scene, engine, notify, self.connections,
                                          server.get_clients, fps, server.initial_camera)
        with tabs.add_tab("Population", viser.Icon.USERS):
            self.population = PopulationPanel(gui, self.scene, engine, self.playback, notify)
        with tabs.add_tab("Archive", viser.Icon.CHART_GRID_DOTS):
            self.archive = ArchivePanel(gui, engine, self.playback, notify)
        with tabs.add_tab("Runs", viser.Icon.CHART_DOTS):
            self.runs = RunsPanel(gui, engine, self.settings, self.playback, notify)
        with tabs.add_tab("Files", viser.Icon.FILES):
            self.files = FilesPanel(gui, engine, self.playback, self.settings, notify)
        self._notify = notify
        self.panels = (self.run, self.settings, self.playback, self.population, self.archive,
                       self.runs, self.files)
        self._relay = EventRelay(self._on_event)  # the GA never waits for the page
        engine.subscribe(self._relay)

    def _on_event(self, event: str, payload: Any) -> None:
        for panel in self.panels:
            try:
                panel.on_event(event, payload)
            except Exception:  # one panel's trouble must not silence the others
                log.exception("%s failed on %s", type(panel).__name__, event)
        if event == "error":
            self._notify(None, "Run paused", payload, everyone=True)

    def connections(self) -> int:
        """Open WebSocket connections, registered as clients or not (viser keeps them in
        its websocket server; fall back to the registered clients)."""
        states = getattr(getattr(self.server, "_websock_server", None), "_client_state_from_id",
                         None)
        return len(states) if isinstance(states, dict) else len(self.server.get_clients())

    def close(self) -> None:
        self._relay.close()
        self.runs.close()
        self.playback.close()
