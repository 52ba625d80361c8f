"""The 2D world extruded into 3D: circles as cylinders (a marker shows each one's rotation),
beams as boxes, on ground to the horizon (any terrain, see ``place``) labelled every 10
units near the view, the head's trail and a label with time and distance.

2D (x, y) maps to 3D (x, lane, y) with +z up; a body's 2D angle theta becomes a rotation of
-theta about the 3D y axis. Creatures sit in lanes (a few, side by side) or in a grid (a
whole population). All beams of all shown creatures are one batched mesh, all circles
another, all markers a third: a frame of playback is a handful of node updates whatever the
number of creatures. Everything hangs under ``/world``, which slides (along x, and up or
down with the ground under it) to keep the first creature where the camera looks (lanes
only): the camera itself stays put. Works on any viser scene: the live server's, or a
private one used to export HTML.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Sequence
from contextlib import AbstractContextManager, nullcontext
from dataclasses import dataclass

import numpy as np
import viser

from .. import LabConfig, Layout, Terrain
from . import place

LANE_WIDTH = 8.0
BEAM_DEPTH = 2.0
CIRCLE_DEPTH = 3.2
GRID_PITCH = 60.0      # x between the columns of a population grid
BEAM_COLOURS = [(240, 140, 40), (70, 160, 230), (120, 200, 90), (200, 90, 190), (230, 200, 60),
                (90, 210, 200), (230, 90, 90), (150, 150, 150)]
CIRCLE_COLOUR = (60, 60, 70)
ELITE_COLOUR = (235, 185, 30)
MARKER_COLOUR = (245, 245, 245)
PICKED_COLOUR = (255, 40, 150)  # a picked member's frame and beams: no rank's colour
PICKED_LIGHTEN = 0.6            # ... and its circles go this far towards white
CAMERA_POSITION = (0.0, -40.0, 12.0)  # the world slides under a camera that stays put
CAMERA_LOOK_AT = (0.0, 0.0, 2.5)
MARK_EVERY = 10
MARKS_TO = 600
MARKS = np.arange(MARK_EVERY, MARKS_TO + 1, MARK_EVERY)
MARKS_NEAR = 36.0      # x either side of the view's centre where marks are labelled
GROUND_FROM, GROUND_TO = -150.0, 850.0


def box_mesh(sx: float, sy: float, sz: float) -> tuple[np.ndarray, np.ndarray]:
    v = np.array([[x, y, z] for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)])
    v *= (sx, sy, sz)
    f = np.array([[0, 2, 1], [1, 2, 3], [4, 5, 6], [5, 7, 6], [0, 1, 4], [1, 5, 4],
                  [2, 6, 3], [3, 6, 7], [0, 4, 2], [2, 4, 6], [1, 3, 5], [3, 7, 5]])
    return v.astype(np.float32), f.astype(np.uint32)


def cylinder_mesh(radius: float, depth: float, sides: int = 40) -> tuple[np.ndarray, np.ndarray]:
    """A smooth cylinder whose axis is the 3D y axis (the extrusion direction): the side
    and each cap have their own vertices, so the side shades round and the caps flat."""
    a = np.linspace(0, 2 * np.pi, sides, endpoint=False)
    ring = np.stack([radius * np.cos(a), np.zeros(sides), radius * np.sin(a)], 1)
    front, back = ring + (0, -depth / 2, 0), ring + (0, depth / 2, 0)
    v = np.concatenate([front, back, front, back, [[0, -depth / 2, 0], [0, depth / 2, 0]]])
    faces = []
    for i in range(sides):
        j = (i + 1) % sides
        faces += [[i, j, sides + i], [j, sides + j, sides + i]]           # side
        faces += [[4 * sides, 2 * sides + j, 2 * sides + i],                # front cap
                  [4 * sides + 1, 3 * sides + i, 3 * sides + j]]            # back cap
    return v.astype(np.float32), np.array(faces, dtype=np.uint32)


def y_rotations(theta: np.ndarray) -> np.ndarray:
    """wxyz quaternions of a rotation by -theta about +y (a 2D angle theta in the x-z plane)."""
    half = -0.5 * theta
    q = np.zeros(theta.shape + (4,))
    q[..., 0], q[..., 2] = np.cos(half), np.sin(half)
    return q


def rank_colours(count: int) -> np.ndarray:
    """A colour per fitness rank: warm (the best) to cool (the worst)."""
    t = np.linspace(0.0, 1.0, max(count, 1))[:, None]
    warm, mid, cool = np.array([230, 90, 40]), np.array([240, 200, 60]), np.array([70, 120, 200])
    out = np.where(t < 0.5, warm + (mid - warm) * t * 2, mid + (cool - mid) * (t - 0.5) * 2)
    return out.astype(np.uint8)


@dataclass(frozen=True)
class Placement:
    """Where each shown creature sits: an x offset and a lane (y)."""

    dx: np.ndarray
    lane_y: np.ndarray

    @classmethod
    def lanes(cls, count: int) -> Placement:
        return cls(np.zeros(count), np.arange(count) * LANE_WIDTH)

    @classmethod
    def grid(cls, count: int) -> Placement:
        """Columns GRID_PITCH apart, lanes LANE_WIDTH apart: about as deep as wide."""
        rows = grid_rows(count)
        k = np.arange(count)
        return cls((k // rows) * GRID_PITCH, (k % rows) * LANE_WIDTH)


def grid_rows(count: int) -> int:
    return max(1, int(np.ceil(np.sqrt(count * GRID_PITCH / LANE_WIDTH))))


def lane_box(x: tuple[float, float], y: tuple[float, float], terrain: Terrain,
             height: float, lift: float = 0.08) -> np.ndarray:
    """The edges of a box standing on the ground as (k, 2, 3) segments: an outline on the
    ground (its long sides follow the terrain every unit of x, so it lies on any ground,
    never under it), the same ``height`` higher, and posts at the corners between them (seen
    over the creatures in front, where the outline on the ground is hidden)."""
    xs = np.linspace(x[0], x[1], max(2, int(np.ceil(x[1] - x[0])) + 1))
    z = terrain.height(xs) + lift
    edges = []
    for up in (0.0, height):
        for yy in y:
            line = np.stack([xs, np.full(len(xs), yy), z + up], 1)
            edges.append(np.stack([line[:-1], line[1:]], 1))
        edges += [np.array([[[xx, y[0], zz + up], [xx, y[1], zz + up]]])
                  for xx, zz in ((xs[0], z[0]), (xs[-1], z[-1]))]
    edges += [np.array([[[xx, yy, zz], [xx, yy, zz + height]]])
              for xx, zz in ((xs[0], z[0]), (xs[-1], z[-1])) for yy in y]
    return np.concatenate(edges).astype(np.float32)


class CreatureScene:
    """The ground, the marks and the creatures of one scene."""

    def __init__(self, scene: viser.SceneApi, config: LabConfig, lanes: int = 1,
                 atomic: Callable[[], AbstractContextManager[None]] = nullcontext) -> None:
        self.scene = scene
        self._atomic = atomic  # one frame, one message window per client
        place.light(scene)
        self.world = scene.add_frame("/world", show_axes=False)
        self._ground_key: tuple[object, ...] | None = None
        self.config, self.count, self.grid = config, 0, False
        self.layout = Layout.of(config.body)
        self.placement = Placement.lanes(0)
        self.beams: viser.BatchedMeshHandle | None = None
        self.circles: viser.BatchedMeshHandle | None = None
        self.markers: viser.BatchedMeshHandle | None = None
        self.trail: viser.LineSegmentsHandle | None = None
        self.head_label: viser.LabelHandle | None = None
        self._lane_labels: list[viser.LabelHandle] = []
        self.picked: int | None = None   # the member framed in a grid (see pick)
        self._picked_frame: viser.LineSegmentsHandle | None = None
        self._colours = (np.zeros((0, 3), np.uint8), np.zeros((0, 3), np.uint8))  # unpicked
        self._lock = threading.RLock()    # pick (a page's thread) against a new grid
        self.set_creatures(config, lanes)

    # --- the ground ------------------------------------------------------------------------
    def _ground(self, config: LabConfig, width: float, y0: float) -> None:
        key = (config.world, config.body.segments, width, y0)
        if key == self._ground_key:
            return
        self._ground_key = key
        s = self.scene
        terrain = Terrain.of(config.world, Layout.of(config.body))
        self._terrain = terrain
        place.ground(s, terrain, GROUND_FROM, GROUND_TO, (y0, y0 + width))
        s.add_box("/world/start", dimensions=(0.4, width, 0.06), color=(220, 40, 40),
                  position=(0.0, y0 + width / 2, float(terrain.height(np.zeros(1))[0]) + 0.03))
        s.add_label("/world/start/label", "start", position=(0.0, -width / 2, 0.1))
        heights = terrain.height(MARKS.astype(float))
        self._marks = [s.add_label(f"/world/marks/{m}", f"{m}", position=(
            float(m), y0, float(h) + 0.1), visible=False) for m, h in zip(MARKS, heights)]
        self._marks_near: tuple[int, int] | None = None

    def _show_marks(self, x: float) -> None:
        """Label only the marks near ``x``: far ones would pile up at the horizon."""
        near = int(np.searchsorted(MARKS, x - MARKS_NEAR)), int(np.searchsorted(
            MARKS, x + MARKS_NEAR))
        if near == self._marks_near:
            return
        self._marks_near = near
        for k, label in enumerate(self._marks):
            visible = near[0] <= k < near[1]
            if label.visible != visible:
                label.visible = visible

    # --- the creatures ----------------------------------------------------------------------
    def set_creatures(self, config: LabConfig, count: int, grid: bool = False,
                      labels: Sequence[str] = (), elites: int = 0) -> None:
        """(Re)create the batched meshes for ``count`` creatures of this config, in lanes or
        a grid, coloured by lane (lanes) or by rank with the elites' circles gold (grid).
        Drops the pick: a new grid may rank another generation."""
        with self._lock:
            self._set_creatures(config, count, grid, labels, elites)

    def _set_creatures(self, config: LabConfig, count: int, grid: bool,
                       labels: Sequence[str], elites: int) -> None:
        self.picked = None  # the new beams come in their own colours: only the frame to drop
        self._unpick()
        body = config.body
        layout = Layout.of(body)
        placement = Placement.grid(count) if grid else Placement.lanes(count)
        rows = min(grid_rows(count), count) if grid else max(count, 8)
        self._ground(config, LANE_WIDTH * rows, -LANE_WIDTH / 2)
        n_beams, n_circles = body.segments * count, len(layout.circles) * count
        if grid:
            per = rank_colours(count)
        else:
            per = np.array([BEAM_COLOURS[k % len(BEAM_COLOURS)] for k in range(count)])
        beam_colours = np.repeat(per, body.segments, axis=0).astype(np.uint8)
        circle_colours = np.tile(np.array(CIRCLE_COLOUR, np.uint8), (n_circles, 1))
        if grid and elites:
            circle_colours[:elites * len(layout.circles)] = ELITE_COLOUR
        bv, bf = box_mesh(body.beam_width, BEAM_DEPTH, body.beam_height)
        cv, cf = cylinder_mesh(body.radius, CIRCLE_DEPTH)
        mv, mf = box_mesh(0.5 * body.radius, 0.12, 0.22 * body.radius)
        identity = np.tile([1.0, 0, 0, 0], (n_circles, 1))
        self._colours = beam_colours, circle_colours
        self.beams = self.scene.add_batched_meshes_simple(
            "/world/creatures/beams", bv, bf, batched_wxyzs=np.tile([1.0, 0, 0, 0], (n_beams, 1)),
            batched_positions=np.zeros((n_beams, 3)), batched_colors=beam_colours,
            flat_shading=True)
        self.circles = self.scene.add_batched_meshes_simple(
            "/world/creatures/circles", cv, cf, batched_wxyzs=identity,
            batched_positions=np.zeros((n_circles, 3)), batched_colors=circle_colours)
        self.markers = self.scene.add_batched_meshes_simple(
            "/world/creatures/markers", mv, mf, batched_wxyzs=identity,
            batched_positions=np.zeros((n_circles, 3)), batched_colors=MARKER_COLOUR,
            cast_shadow=False)
        for old in self._lane_labels:
            old.remove()
        self._lane_labels = [
            self.scene.add_label(f"/world/lanes/{k}", text,
                                 position=(float(placement.dx[k]) - 9.0,
                                           float(placement.lane_y[k]), 1.0),
                                 font_screen_scale=0.7 if grid else 1.0)
            for k, text in enumerate(labels[:count])]
        if self.trail is not None:
            self.trail.remove()
            self.trail = None
        if self.head_label is None:
            self.head_label = self.scene.add_label("/world/head", "", position=(0, 0, 8.0))
        self.head_label.visible = not grid
        # last: what the rest of the page (and the tests) read
        self.layout, self.placement = layout, placement
        self.config, self.count, self.grid = config, count, grid
        if count:  # at the start, not heaped at the origin, until the first frame
            self.pose(self.at_rest(), follow=not grid)

    def at_rest(self) -> np.ndarray:
        """Every shown creature as it starts: frames (count, bodies, 3)."""
        x = np.array([p.x for p in self.layout.bodies])
        y = np.array([p.y for p in self.layout.bodies]) + self._terrain.height(x)
        return np.broadcast_to(np.stack([x, y, np.zeros_like(x)], 1),
                               (self.count, len(x), 3))

    def pose(self, frames: np.ndarray, follow: bool = True, trail: np.ndarray | None = None,
             caption: str | None = None) -> float:
        """Show one frame per creature: ``frames`` (count, bodies, 3) of x, y, angle; the
        first creature's head ``trail`` ((k, 2) points so far) and ``caption``. Returns the
        x the view follows (the first creature's mean x)."""
        lay, place = self.layout, self.placement
        dx, lane = place.dx[:, None], place.lane_y[:, None]
        beams = frames[:, lay.beams]
        bpos = np.stack([beams[..., 0] + dx, np.broadcast_to(lane, beams.shape[:2]),
                         beams[..., 1]], -1).reshape(-1, 3)
        circles = frames[:, lay.circles]
        cpos = np.stack([circles[..., 0] + dx, np.broadcast_to(lane, circles.shape[:2]),
                         circles[..., 1]], -1)
        angle = circles[..., 2]
        reach = 0.6 * self.config.body.radius
        mpos = cpos + np.stack([reach * np.cos(angle), np.full(angle.shape, -CIRCLE_DEPTH / 2),
                                reach * np.sin(angle)], -1)
        bq = y_rotations(beams[..., 2]).reshape(-1, 4)
        cq = y_rotations(angle).reshape(-1, 4)
        head = frames[0, lay.head]
        x = float(frames[0, :, 0].mean())
        follow = follow and not self.grid
        # up and down too: on a slope, steps or bumps the ground under it stays level in view
        z = float(self._terrain.height(frames[0, :, 0]).mean()) if follow else 0.0
        assert self.beams is not None and self.circles is not None and self.markers is not None
        with self._atomic():
            self.beams.batched_positions, self.beams.batched_wxyzs = bpos, bq
            self.circles.batched_positions, self.circles.batched_wxyzs = cpos.reshape(-1, 3), cq
            self.markers.batched_positions, self.markers.batched_wxyzs = \
                mpos.reshape(-1, 3), cq
            self.world.position = (-x, 0.0, -z) if follow else (0.0, 0.0, 0.0)
            self._show_marks(x if follow else 0.0)
            if self.head_label is not None and caption is not None and not self.grid:
                self.head_label.position = (float(head[0]), 0.0, float(head[1]) + 6.0)
                self.head_label.text = caption
            if trail is not None and len(trail) > 1 and not self.grid:
                self._trail(trail)
        return x

    def _trail(self, points: np.ndarray) -> None:
        seg = np.stack([points[:-1], points[1:]], 1)          # (k - 1, 2, 2)
        xyz = np.zeros(seg.shape[:2] + (3,), dtype=np.float32)
        xyz[..., 0] = seg[..., 0]
        xyz[..., 1] = -CIRCLE_DEPTH / 2 - 0.3
        xyz[..., 2] = self._terrain.height(seg[..., 0]) + 0.05
        if self.trail is None:
            self.trail = self.scene.add_line_segments("/world/trail", xyz, (220, 60, 40),
                                                      thickness=0.25)
        else:
            self.trail.points = xyz
            self.trail.colors = np.tile(np.array([220, 60, 40], np.uint8), (len(xyz), 2, 1))

    # --- a picked member ---------------------------------------------------------------------
    def pick(self, index: int | None) -> None:
        """Frame member ``index`` of a grid in its lane and lighten its beams; None, or a
        member the scene does not show in a grid, takes the frame away."""
        with self._lock:
            if index is None or not self.grid or not 0 <= index < self.count:
                self._unpick()
                return
            body = self.config.body
            start = np.array([p.x for p in self.layout.bodies])
            dx, lane = float(self.placement.dx[index]), float(self.placement.lane_y[index])
            # its lane, from its label to past where its head crawls in a replay, as high
            x = (dx - 16.0, dx + float(start.max()) + 12.0)  # its label too
            y = (lane - LANE_WIDTH / 2 + 0.4, lane + LANE_WIDTH / 2 - 0.4)
            box = lane_box(x, y, self._terrain, 2 * body.radius + 1.0)
            self._picked_frame = self.scene.add_line_segments(
                "/world/picked", box, PICKED_COLOUR, thickness=3.0, thickness_units="screen")
            beams, circles = (c.copy() for c in self._colours)
            beams[index * body.segments:(index + 1) * body.segments] = PICKED_COLOUR
            per = len(self.layout.circles)
            mine = circles[index * per:(index + 1) * per]
            mine += ((255 - mine) * PICKED_LIGHTEN).astype(np.uint8)
            assert self.beams is not None and self.circles is not None
            self.beams.batched_colors, self.circles.batched_colors = beams, circles
            self.picked = index

    def _unpick(self) -> None:
        if self._picked_frame is not None:
            self._picked_frame.remove()
            self._picked_frame = None
        if self.picked is not None and self.beams is not None and self.circles is not None:
            self.beams.batched_colors, self.circles.batched_colors = self._colours
        self.picked = None

    def grid_position(self, index: int) -> tuple[float, float]:
        """Where creature ``index`` starts in the scene: its middle's x, its lane."""
        start = np.array([p.x for p in self.layout.bodies])
        middle = (float(start.min()) + float(start.max())) / 2
        return float(self.placement.dx[index]) + middle, float(self.placement.lane_y[index])

    def close_view(self, index: int) -> tuple[tuple[float, float, float],
                                             tuple[float, float, float]]:
        """A camera's position and look-at for creature ``index`` of a grid: near, and
        steep enough to see it over the lanes in front."""
        x, lane = self.grid_position(index)
        start = np.array([p.x for p in self.layout.bodies])
        reach = max(24.0, 1.2 * float(np.ptp(start)))
        return (x - 0.2 * reach, lane - 0.9 * reach, 0.8 * reach), (x, lane, 1.0)

