"""A gait as an animation to share: one creature's recorded poses drawn side on, written as a
GIF (Pillow) or a video (``.mp4``/``.webm``, through the ``[video]`` extra's imageio-ffmpeg).

Data flows one way: genome and config in, ``simulate(record=True)``'s poses (or poses the
caller already recorded), frames out. A frame shows the ground (its terrain, a scale that
counts from the start, the distance so far as a red line), the creature (beams, circles with
a spoke that shows their turn, welds, hinge pins) under a camera that follows it, and a
label with time and distance as the lab's playback labels them (and the playback speed,
unless 1x). Frames are drawn at SUPERSAMPLE times their size and shrunk (smooth edges), then
mapped onto one small palette that every frame shares (no flicker, small files).
"""

from __future__ import annotations

import io
import math
import os
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from ..errors import ConfigError
from ..model.config import LabConfig
from ..model.genome import Genome
from ..model.physics import Layout, Terrain, check_engine
from ..model.simulation import simulate
from ..runs.lifecycle import check_stop

SUFFIXES = (".gif", ".mp4", ".webm")
MAX_SECONDS = 600.0
MAX_FPS = 50.0             # a GIF's delays are in hundredths of a second: 2 is the shortest
MAX_SIDE = 1920
MAX_PIXELS = 300_000_000   # frames x width x height: what is held in memory at once
SUPERSAMPLE = 3
COLOURS = 24               # the shared palette: the scene's own colours, then the blends

SKY = (246, 243, 236)
GROUND = (226, 215, 190)
GROUND_EDGE = (150, 133, 104)
TICK = (128, 115, 90)
START = (214, 52, 40)
TEXT = (44, 44, 50)
MUTED = (128, 122, 110)
BEAM = (240, 140, 40)      # the lab's first lane
BEAM_EDGE = (168, 88, 22)
CIRCLE = (62, 62, 72)      # the lab's circles
CIRCLE_EDGE = (32, 32, 38)
SPOKE = (236, 236, 236)
PIN = (252, 250, 245)
SCENE = (SKY, GROUND, GROUND_EDGE, TICK, START, TEXT, MUTED, BEAM, BEAM_EDGE, CIRCLE,
         CIRCLE_EDGE, SPOKE, PIN)


@dataclass(frozen=True)
class _Options:
    seconds: float
    fps: float
    speed: float
    width: int
    height: int

    def __post_init__(self) -> None:
        def check(name: str, value: float, lo: float, hi: float, lo_open: bool = False) -> None:
            if isinstance(value, bool) or not isinstance(value, (int, float)) or \
                    not math.isfinite(value) or not lo <= value <= hi or \
                    (lo_open and value == lo):
                span = f"({lo:g}, {hi:g}]" if lo_open else f"[{lo:g}, {hi:g}]"
                raise ConfigError(f"render: {name} must be in {span}; got {value!r}")
        check("seconds", self.seconds, 0.0, MAX_SECONDS, lo_open=True)
        check("fps", self.fps, 1.0, MAX_FPS)
        check("speed", self.speed, 0.0, 100.0, lo_open=True)
        for name, side in (("width", self.width), ("height", self.height)):
            if isinstance(side, bool) or not isinstance(side, int):
                raise ConfigError(f"render: {name} must be a whole number of pixels; "
                                  f"got {side!r}")
            check(name, side, 64, MAX_SIDE)
        if self.frames * self.width * self.height > MAX_PIXELS:
            raise ConfigError(f"render: {self.frames} frames of {self.width} x {self.height} "
                              f"is too much to hold; shorten seconds, or lower fps or the size")

    @property
    def frames(self) -> int:
        """Frames in the loop: ``seconds`` of simulated time at ``speed`` times real time."""
        return max(1, round(self.seconds * self.fps / self.speed))


def _suffix(out: str | os.PathLike[str]) -> str:
    suffix = Path(out).suffix.lower()
    if suffix not in SUFFIXES:
        raise ConfigError(f"render: the output's suffix picks the format: one of "
                          f"{', '.join(SUFFIXES)}; got {Path(out).name!r}")
    return suffix


def _poses(genome: Genome, config: LabConfig, seconds: float,
           poses: np.ndarray | None) -> np.ndarray:
    """Every body's (x, y, angle) at every tick up to ``seconds``: recorded here unless
    given; a creature that blew up (its recording ends early, or turns non-finite) holds its
    last pose."""
    bodies = len(Layout.of(config.body).bodies)
    if poses is None:
        check_engine(config.body)
        poses = simulate([genome], config, times=(seconds,), record=True,
                         check=check_stop)[0].frames
        assert poses is not None
    poses = np.asarray(poses, dtype=np.float64)
    if poses.ndim != 3 or poses.shape[1:] != (bodies, 3) or not len(poses):
        raise ConfigError(f"render: poses must be (ticks, {bodies}, 3) for this body; "
                          f"got shape {poses.shape}")
    bad = np.flatnonzero(~np.isfinite(poses).all(axis=(1, 2)))
    poses = poses[:max(1, int(bad[0]))] if len(bad) else poses
    if not np.isfinite(poses).all():
        raise ConfigError("render: the creature's first pose is not finite")
    ticks = round(seconds / config.world.step) + 1
    return np.concatenate([poses, np.repeat(poses[-1:], max(0, ticks - len(poses)), 0)])


def _smooth(values: np.ndarray, window: int) -> np.ndarray:
    """A centred moving average (edges held): the camera glides instead of shaking."""
    if window < 2 or len(values) < 2:
        return values
    padded = np.pad(values, (window // 2, window - 1 - window // 2), mode="edge")
    return np.convolve(padded, np.ones(window) / window, mode="valid")


def _nice(at_least: float) -> float:
    """The smallest 1, 2 or 5 times a power of ten that is at least ``at_least``."""
    power = 10.0 ** math.floor(math.log10(at_least))
    return next(m * power for m in (1, 2, 5, 10) if m * power >= at_least)


class _Painter:
    """Draws frame k of one recording; world units to pixels by a fixed scale around a
    camera that follows the creature."""

    def __init__(self, poses: np.ndarray, config: LabConfig, o: _Options) -> None:
        self.config, self.o = config, o
        self.layout = layout = Layout.of(config.body)
        self.terrain = Terrain.of(config.world, layout)
        dt = config.world.step
        self.times = np.arange(o.frames) * o.speed / o.fps
        self.ticks = np.minimum(np.round(self.times / dt).astype(int), len(poses) - 1)
        self.poses = poses
        if config.fitness.distance == "com":  # the distance the config's fitness measures
            weights = layout.masses / layout.masses.sum()
            x = poses[:, :, 0] @ weights
        else:
            x = poses[:, layout.head, 0]
        self.origin = float(x[0])  # the scale counts from where the measured point starts
        self.distance = x - self.origin
        self.measured = x
        centre = _smooth(poses[:, :, 0].mean(axis=1), round(1.5 / dt))
        self.cam_x = centre
        self.cam_y = _smooth(self.terrain.height(centre), round(1.5 / dt))
        # One scale for the whole loop: the creature's length fills ~70 % of the width, and
        # its highest pose fits between the label and the ground line.
        radius = config.body.radius
        shown = poses[self.ticks]
        length = float((shown[:, :, 0].max(axis=1) - shown[:, :, 0].min(axis=1)).max())
        rise = float((shown[:, :, 1].max(axis=1) - self.cam_y[self.ticks]).max()) + radius
        self.ground_at = 0.72 * o.height
        self.top = 0.17 * o.height
        self.scale = min(0.7 * o.width / (length + 2 * radius),
                         (self.ground_at - self.top) / max(rise, 2 * radius))
        self.major = _nice(90.0 / self.scale)                 # a labelled tick every >= 90 px
        self.minor = self.major / (5 if self.major / 5 * self.scale >= 10 else 2)
        s = SUPERSAMPLE
        self.font = ImageFont.load_default(size=max(9, round(0.075 * o.height)) * s)
        self.small = ImageFont.load_default(size=max(8, round(0.06 * o.height)) * s)
        self.title = f"{config.body.segments} segments  ·  {config.body.engine}" + \
            (f"  ·  {o.speed:g}x" if o.speed != 1 else "")

    def _px(self, x: np.ndarray, y: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray]:
        """World points to (supersampled) pixels in frame k."""
        tick = self.ticks[k]
        s, o = SUPERSAMPLE, self.o
        px = ((x - self.cam_x[tick]) * self.scale + o.width / 2) * s
        py = (self.ground_at - (y - self.cam_y[tick]) * self.scale) * s
        return px, py

    def _at(self, x: float, y: float, k: int) -> tuple[float, float]:
        px, py = self._px(np.array([x]), np.array([y]), k)
        return float(px[0]), float(py[0])

    def frame(self, k: int) -> Image.Image:
        s, o = SUPERSAMPLE, self.o
        img = Image.new("RGB", (o.width * s, o.height * s), SKY)
        draw = ImageDraw.Draw(img)
        self._ground(draw, k)
        self._creature(draw, self.poses[self.ticks[k]], k)
        t, d = float(self.times[k]), float(self.distance[self.ticks[k]])
        pad = round(0.03 * o.height) * s
        draw.text((pad, pad), f"t = {t:.1f} s  ·  distance {d:.1f}", fill=TEXT,
                  font=self.font)
        draw.text((o.width * s - pad, pad), self.title, fill=MUTED, font=self.small,
                  anchor="ra")
        return img.reduce(s)

    def _ground(self, draw: ImageDraw.ImageDraw, k: int) -> None:
        s, o, terrain = SUPERSAMPLE, self.o, self.terrain
        half = (o.width / 2 + 4) / self.scale
        tick = self.ticks[k]
        lo, hi = self.cam_x[tick] - half, self.cam_x[tick] + half
        inner = (terrain.xs > lo) & (terrain.xs < hi)
        xs = np.concatenate([[lo], terrain.xs[inner], [hi]])
        ys = np.concatenate([terrain.height(np.array([lo])), terrain.ys[inner],
                             terrain.height(np.array([hi]))])
        px, py = self._px(xs, ys, k)
        edge = list(zip(px.tolist(), py.tolist()))
        bottom = o.height * s + s
        draw.polygon([*edge, (edge[-1][0], bottom), (edge[0][0], bottom)], fill=GROUND)
        # The distance so far, as a red line just under the surface.
        a, b = self.origin, float(self.measured[tick])
        if abs(b - a) * self.scale > 1:
            path = np.linspace(min(a, b), max(a, b), 60)
            hx, hy = self._px(path, terrain.height(path), k)
            draw.line(list(zip(hx.tolist(), (hy + 3 * s).tolist())), fill=START, width=2 * s)
        draw.line(edge, fill=GROUND_EDGE, width=2 * s)
        # The scale: a tick every ``minor`` units, labelled every ``major``; 0 is the start.
        first = math.ceil((lo - self.origin) / self.minor)
        last = math.floor((hi - self.origin) / self.minor)
        every = round(self.major / self.minor)
        for m in range(first, last + 1):
            x = self.origin + m * self.minor
            tx, ty = self._at(x, float(terrain.height(np.array([x]))[0]), k)
            major = m % every == 0
            colour = START if m == 0 else TICK
            length = (7 if major else 4) * s
            draw.line([(tx, ty), (tx, ty + length)], fill=colour, width=(2 if major else 1) * s)
            label = "start" if m == 0 else f"{m * self.minor:g}"
            half_width = self.small.getlength(label) / 2
            if major and half_width < tx < o.width * s - half_width:  # whole labels only
                draw.text((tx, ty + length + 2 * s), label, fill=colour, font=self.small,
                          anchor="ma")

    def _creature(self, draw: ImageDraw.ImageDraw, pose: np.ndarray, k: int) -> None:
        s, lay, body = SUPERSAMPLE, self.layout, self.config.body
        r = body.radius * self.scale * s
        arrays = self._px(pose[:, 0], pose[:, 1], k)
        px, py = arrays[0].tolist(), arrays[1].tolist()
        for w in lay.welds:  # a weld holds two circles rigidly: a bar between their centres
            draw.line([(px[w.a], py[w.a]), (px[w.b], py[w.b])], fill=CIRCLE,
                      width=max(s, round(0.9 * r)))
        for c in lay.circles.tolist():
            x, y, angle = px[c], py[c], float(pose[c, 2])
            draw.ellipse([x - r, y - r, x + r, y + r], fill=CIRCLE, outline=CIRCLE_EDGE,
                         width=s)
            draw.line([(x, y), (x + 0.72 * r * math.cos(angle), y - 0.72 * r * math.sin(angle))],
                      fill=SPOKE, width=max(s, round(0.16 * r)))
        hw, hh = body.beam_width / 2, body.beam_height / 2
        corners = np.array([[-hw, -hh], [hw, -hh], [hw, hh], [-hw, hh]])
        for b in lay.beams.tolist():
            cos, sin = math.cos(pose[b, 2]), math.sin(pose[b, 2])
            world = pose[b, :2] + corners @ np.array([[cos, sin], [-sin, cos]])
            bx, by = self._px(world[:, 0], world[:, 1], k)
            draw.polygon(list(zip(bx.tolist(), by.tolist())), fill=BEAM, outline=BEAM_EDGE,
                         width=s)
        pin = max(1.5 * s, 0.3 * body.radius * self.scale * s)
        for h in lay.hinges:  # the motorised joints, where each beam drives a circle
            cos, sin = math.cos(pose[h.beam, 2]), math.sin(pose[h.beam, 2])
            ax, ay = h.beam_anchor
            x, y = self._at(float(pose[h.beam, 0] + cos * ax - sin * ay),
                            float(pose[h.beam, 1] + sin * ax + cos * ay), k)
            draw.ellipse([x - pin, y - pin, x + pin, y + pin], fill=PIN, outline=CIRCLE_EDGE,
                         width=s)


def _frames(genome: Genome, config: LabConfig, o: _Options,
            poses: np.ndarray | None) -> list[Image.Image]:
    painter = _Painter(_poses(genome, config, o.seconds, poses), config, o)
    frames = []
    for k in range(o.frames):
        check_stop()  # a stop's safe point, frame by frame
        frames.append(painter.frame(k))
    return frames


def _gif(frames: list[Image.Image], fps: float) -> bytes:
    """One palette for all frames: the scene's colours (so none is lost, however rare),
    then the edges' blends, from a few frames side by side."""
    picks = frames[:: max(1, len(frames) // 4)][:4]
    sample = Image.new("RGB", (frames[0].width, frames[0].height * len(picks)))
    for i, f in enumerate(picks):
        sample.paste(f, (0, i * f.height))
    blends = sample.quantize(COLOURS - len(SCENE), method=Image.Quantize.MEDIANCUT)
    colours = [c for rgb in SCENE for c in rgb] + \
        (blends.getpalette() or [])[:3 * (COLOURS - len(SCENE))]
    palette = Image.new("P", (1, 1))
    palette.putpalette(colours)
    indexed = [f.quantize(palette=palette, dither=Image.Dither.NONE) for f in frames]
    # A GIF counts delays in hundredths of a second: round the running total, not each
    # delay, so any fps keeps real time on average.
    ends = np.round(np.arange(1, len(frames) + 1) * 100 / fps).astype(int)
    delays = (10 * np.diff(ends, prepend=0)).tolist()
    buf = io.BytesIO()
    indexed[0].save(buf, format="GIF", save_all=True, append_images=indexed[1:],
                    duration=delays, loop=0, optimize=True)
    return buf.getvalue()


def _video(frames: list[Image.Image], path: Path, fps: float) -> None:
    try:
        import imageio_ffmpeg
    except ImportError:
        raise ConfigError(f"render: writing {path.suffix} needs imageio-ffmpeg: "
                          "pip install 'creepture-lab[video]' (or write a .gif)") from None
    codec = "libvpx-vp9" if path.suffix.lower() == ".webm" else "libx264"
    writer = imageio_ffmpeg.write_frames(str(path), frames[0].size, fps=fps, codec=codec,
                                         macro_block_size=2, ffmpeg_log_level="error")
    writer.send(None)
    for f in frames:
        writer.send(f.tobytes())
    writer.close()


def render_gif(genome: Genome, config: LabConfig, *, seconds: float = 6.0, fps: float = 15.0,
               speed: float = 1.0, width: int = 480, height: int = 200,
               poses: np.ndarray | None = None) -> bytes:
    """An animated GIF (looping) of ``genome``'s gait under ``config``: ``seconds`` of
    simulated time at ``speed`` times real time, ``fps`` frames a second (so seconds x fps /
    speed frames), ``width`` x ``height`` pixels. ``poses`` (ticks, bodies, 3), as
    ``simulate(record=True)`` records them at ``config.world.step``, are drawn instead of
    simulating again. Bad options raise a one-line ConfigError."""
    o = _Options(seconds, fps, speed, width, height)
    return _gif(_frames(genome, config, o, poses), fps)


def render(genome: Genome, config: LabConfig, out: str | os.PathLike[str], *,
           seconds: float = 6.0, fps: float = 15.0, speed: float = 1.0, width: int = 480,
           height: int = 200) -> Path:
    """Write ``genome``'s gait under ``config`` to ``out``, whose suffix picks the format:
    ``.gif``, or ``.mp4``/``.webm`` (needs the ``[video]`` extra); options as
    ``render_gif``'s. Returns the path written."""
    o = _Options(seconds, fps, speed, width, height)
    suffix, path = _suffix(out), Path(out)
    if not path.parent.is_dir():
        raise ConfigError(f"render: no such directory {path.parent} for {path.name}")
    check_engine(config.body)
    if suffix != ".gif":  # even sides for yuv420p, the pixel format players expect
        o = replace(o, width=o.width + o.width % 2, height=o.height + o.height % 2)
        _video(_frames(genome, config, o, None), path, fps)
        return path
    path.write_bytes(_gif(_frames(genome, config, o, None), fps))
    return path
