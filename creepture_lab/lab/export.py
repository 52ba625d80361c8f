"""The playback as one self-contained HTML file (viser's scene serializer), playable from disk.

The frames are rendered on a private viser server bound to loopback on a free port, so the
live page's clients never see the export being made.
"""

from __future__ import annotations

import html
import socket
from string import Template

import viser

from .. import __version__
from . import assets
from .playback import Recording
from .scene import CAMERA_LOOK_AT, CAMERA_POSITION, CreatureScene

EXPORT_FPS = 30


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def playback_html(rec: Recording) -> str:
    server = viser.ViserServer(host="127.0.0.1", port=_free_port(), verbose=False)
    try:
        server.scene.set_up_direction("+z")
        server.initial_camera.position = CAMERA_POSITION
        server.initial_camera.look_at = CAMERA_LOOK_AT
        scene = CreatureScene(server.scene, rec.config)
        scene.set_creatures(rec.config, rec.frames.shape[0], grid=rec.grid, labels=rec.labels,
                            elites=rec.elites)
        scene.pose(rec.frame(0.0))
        serializer = server.get_scene_serializer()
        frames = int(rec.seconds * EXPORT_FPS)
        for k in range(frames + 1):
            scene.pose(rec.frame(k / EXPORT_FPS))
            serializer.insert_sleep(1.0 / EXPORT_FPS)
        page = serializer.as_html()
    finally:
        server.stop()
    details = "; ".join(f"{label}: fitness {f:.3f}, distance "
                        + ", ".join(f"{d:.1f} at {t:g} s" for t, d in sorted(dist.items()))
                        for label, f, dist in zip(rec.labels, rec.fitness, rec.distances))
    overlay = Template(assets.text("replay_overlay.html")).substitute(
        title=html.escape(f"{rec.config.body.segments} segments, {len(rec.labels)} shown"),
        details=html.escape(details), seconds=f"{rec.seconds:g}", version=__version__)
    end = page.rindex("</body>")
    return page[:end] + overlay + page[end:]
