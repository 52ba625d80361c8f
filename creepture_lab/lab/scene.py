"""The 2D world extruded into 3D: circles as cylinders, beams as boxes, the ground as a slab
with a mark every 10 units and a start line.

2D (x, y) maps to 3D (x, lane, y) with +z up; a body's 2D angle theta becomes a rotation of
-theta about the 3D y axis. All beams of all shown creatures are one batched mesh, all circles
another, so a frame of playback is a few node updates whatever the number of creatures.
Everything hangs under ``/world``, which slides along x to keep the camera on the creature.
Works on any viser scene: the live server's, or a private one used to export HTML.
"""

from __future__ import annotations

from collections.abc import Callable
from contextlib import nullcontext
from typing import ContextManager

import numpy as np
import viser

from ..config import BodyConfig
from ..physics import Layout

LANE_WIDTH = 8.0
BEAM_DEPTH = 2.0
CIRCLE_DEPTH = 3.2
BEAM_COLOURS = [(240, 140, 40), (70, 160, 230), (120, 200, 90), (200, 90, 190), (230, 200, 60),
                (90, 210, 200), (230, 90, 90), (150, 150, 150)]
CIRCLE_COLOUR = (60, 60, 70)
CAMERA_POSITION = (2.0, -30.0, 9.0)  # the world slides under a camera that stays put
CAMERA_LOOK_AT = (2.0, 0.0, 2.0)
MARK_EVERY = 10
MARKS_TO = 600


def box_mesh(sx: float, sy: float, sz: float) -> tuple[np.ndarray, np.ndarray]:
    v = np.array([[x, y, z] for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)])
    v *= (sx, sy, sz)
    f = np.array([[0, 2, 1], [1, 2, 3], [4, 5, 6], [5, 7, 6], [0, 1, 4], [1, 5, 4],
                  [2, 6, 3], [3, 6, 7], [0, 4, 2], [2, 4, 6], [1, 3, 5], [3, 7, 5]])
    return v.astype(np.float32), f.astype(np.uint32)


def cylinder_mesh(radius: float, depth: float, sides: int = 24) -> tuple[np.ndarray, np.ndarray]:
    """A cylinder whose axis is the 3D y axis (the extrusion direction)."""
    a = np.linspace(0, 2 * np.pi, sides, endpoint=False)
    ring = np.stack([radius * np.cos(a), np.zeros(sides), radius * np.sin(a)], 1)
    front, back = ring + (0, -depth / 2, 0), ring + (0, depth / 2, 0)
    v = np.concatenate([front, back, [[0, -depth / 2, 0], [0, depth / 2, 0]]])
    faces = []
    for i in range(sides):
        j = (i + 1) % sides
        faces += [[i, j, sides + i], [j, sides + j, sides + i],
                  [2 * sides, j, i], [2 * sides + 1, sides + i, sides + j]]
    return v.astype(np.float32), np.array(faces, dtype=np.uint32)


def y_rotations(theta: np.ndarray) -> np.ndarray:
    """wxyz quaternions of a rotation by -theta about +y (a 2D angle theta in the x-z plane)."""
    half = -0.5 * theta
    q = np.zeros(theta.shape + (4,))
    q[..., 0], q[..., 2] = np.cos(half), np.sin(half)
    return q


class CreatureScene:
    """The ground, the marks and the creatures of one scene."""

    def __init__(self, scene: viser.SceneApi, body: BodyConfig, lanes: int = 1,
                 atomic: Callable[[], ContextManager[None]] = nullcontext) -> None:
        self.scene = scene
        self._atomic = atomic  # one frame, one message window per client
        self.world = scene.add_frame("/world", show_axes=False)
        self._ground(lanes)
        self.body, self.lanes = body, 0
        self.beams: viser.BatchedMeshHandle | None = None
        self.circles: viser.BatchedMeshHandle | None = None
        self.set_creatures(body, lanes)

    def _ground(self, lanes: int) -> None:
        s = self.scene
        width = LANE_WIDTH * max(lanes, 8)
        length = MARKS_TO + 200
        s.add_box("/world/ground", dimensions=(length, width, 1.0), color=(205, 195, 170),
                  position=(length / 2 - 150, width / 2 - LANE_WIDTH / 2, -0.5))
        s.add_box("/world/start", dimensions=(0.4, width, 0.06), color=(220, 40, 40),
                  position=(0.0, width / 2 - LANE_WIDTH / 2, 0.03))
        for x in range(MARK_EVERY, MARKS_TO + 1, MARK_EVERY):
            s.add_box(f"/world/marks/{x}", dimensions=(0.15, width, 0.04),
                      color=(120, 110, 90) if x % 50 else (60, 55, 45),
                      position=(float(x), width / 2 - LANE_WIDTH / 2, 0.02))
            s.add_label(f"/world/marks/{x}/label", f"{x}", position=(0.0, -width / 2, 0.1))
        s.add_label("/world/start/label", "start", position=(0.0, -width / 2, 0.1))

    def set_creatures(self, body: BodyConfig, lanes: int) -> None:
        """(Re)create the batched meshes for ``lanes`` creatures of this body."""
        if self.beams is not None and (body, lanes) == (self.body, self.lanes):
            return
        self.body, self.lanes = body, lanes
        self.layout = Layout.of(body)
        n_beams, n_circles = body.segments * lanes, len(self.layout.circles) * lanes
        colours = np.array([BEAM_COLOURS[k % len(BEAM_COLOURS)] for k in range(lanes)
                            for _ in range(body.segments)], dtype=np.uint8)
        bv, bf = box_mesh(body.beam_width, BEAM_DEPTH, body.beam_height)
        # A flat-shaded 9-sided prism: its facets make each circle's rotation visible
        # without a second mesh (one node update less per frame, for every client).
        cv, cf = cylinder_mesh(body.radius, CIRCLE_DEPTH, sides=9)
        self.beams = self.scene.add_batched_meshes_simple(
            "/world/creatures/beams", bv, bf, batched_wxyzs=np.tile([1.0, 0, 0, 0], (n_beams, 1)),
            batched_positions=np.zeros((n_beams, 3)), batched_colors=colours, flat_shading=True,
            side="double")
        self.circles = self.scene.add_batched_meshes_simple(
            "/world/creatures/circles", cv, cf,
            batched_wxyzs=np.tile([1.0, 0, 0, 0], (n_circles, 1)),
            batched_positions=np.zeros((n_circles, 3)), batched_colors=CIRCLE_COLOUR,
            flat_shading=True, side="double")

    def pose(self, frames: np.ndarray, follow: bool = True) -> float:
        """Show one frame per lane: ``frames`` (lanes, bodies, 3) of x, y, angle. Returns
        the x the view follows (the first creature's mean x)."""
        lay = self.layout
        lanes = frames.shape[0]
        lane_y = np.arange(lanes)[:, None] * LANE_WIDTH
        beams = frames[:, lay.beams]
        bpos = np.stack([beams[..., 0], np.broadcast_to(lane_y, beams.shape[:2]),
                         beams[..., 1]], -1).reshape(-1, 3)
        circles = frames[:, lay.circles]  # (lanes, circles, 3)
        cpos = np.stack([circles[..., 0], np.broadcast_to(lane_y, circles.shape[:2]),
                         circles[..., 1]], -1).reshape(-1, 3)
        bq = y_rotations(beams[..., 2]).reshape(-1, 4)
        cq = y_rotations(circles[..., 2]).reshape(-1, 4)
        x = float(frames[0, :, 0].mean())
        with self._atomic():
            self.beams.batched_positions, self.beams.batched_wxyzs = bpos, bq
            self.circles.batched_positions, self.circles.batched_wxyzs = cpos, cq
            self.world.position = (-x if follow else 0.0, 0.0, 0.0)
        return x

