"""Playback: re-simulated recordings of the shown creatures, looped on a clock.

A ``Recording`` is computed in the simulator process (a new best can arrive at any time) and
swapped in whole; the clock thread only indexes frames and hands them to the scene, at
``frame_rate`` frames a second of wall time, whatever the playback speed. Every frame sent is
a frame each open page must render (in software on a machine without a GPU, on the cores
the GA uses), so the rate is capped (``Playback.fps``, the Playback tab's "Frame rate cap")
and nothing is sent while playback is paused.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from .. import Genome, LabConfig, simulate
from .scene import CreatureScene

FPS = 30            # playback frames per wall-clock second with a few viewers (the default cap)
MAX_FPS = 60        # the cap's ceiling: browsers draw at most about this often
FRAME_BUDGET = 160  # frames x connections per second: viser encodes every frame per client
MIN_FPS = 10        # however crowded, playback keeps moving
TIMES = (20.0, 40.0, 60.0)


def frame_rate(connections: int, cap: float = FPS) -> float:
    """Frames per second for this many open connections: ``cap`` for a few, then a shared
    budget (32 fps for 5, 10 fps from 16), so 20 viewers cost the GA's cores what 5 do."""
    return float(min(cap, max(MIN_FPS, FRAME_BUDGET / max(connections, 1))))


@dataclass(frozen=True)
class Recording:
    """Frames (lanes, ticks + 1, bodies, 3), and for the first lane its CPG outputs
    (ticks, num), feet contacts and joint angles (ticks + 1, num)."""

    frames: np.ndarray
    outputs: np.ndarray
    contacts: np.ndarray
    joint_angles: np.ndarray
    dt: float
    config: LabConfig
    labels: tuple[str, ...]
    fitness: tuple[float, ...]
    distances: tuple[dict[float, float], ...]
    genome: Genome               # the first lane's genome (for its network graph)
    grid: bool = False           # a whole population, in a grid
    elites: int = 0

    @property
    def seconds(self) -> float:
        return (self.frames.shape[1] - 1) * self.dt

    def index(self, t: float) -> int:
        return min(round(t / self.dt), self.frames.shape[1] - 1)

    def frame(self, t: float) -> np.ndarray:
        return self.frames[:, self.index(t)]

    def trail(self, t: float, head: int, every: int = 6) -> np.ndarray:
        """The first lane's head path (x, y) up to time t, every ``every`` ticks."""
        return self.frames[0, :self.index(t) + 1:every, head, :2]


def record(items: Sequence[tuple[Genome, LabConfig, str]], seconds: float,
           grid: bool = False, elites: int = 0) -> Recording:
    """Re-simulate each (genome, config, label) for ``seconds`` with every pose recorded
    (same physics, same fitness as the engine's evaluation); items sharing a config are
    simulated as one batch. All configs must share the body's segments and time step."""
    times = [t for t in TIMES if t <= seconds] or [seconds]
    results: list = [None] * len(items)
    by_config: dict[LabConfig, list[int]] = {}
    for k, (_, config, _) in enumerate(items):
        by_config.setdefault(config, []).append(k)
    for config, ks in by_config.items():
        batch = [items[k][0] for k in ks]
        for k, r in zip(ks, simulate(batch, config, times=times, record=True)):
            results[k] = r
    config = items[0][1]
    ticks = round(seconds / config.world.step) + 1

    def padded(a: np.ndarray) -> np.ndarray:  # a creature that blew up holds its last pose
        return np.concatenate([a, np.repeat(a[-1:], max(0, ticks - len(a)), 0)])[:ticks]

    frames = np.stack([padded(r.frames) for r in results]).astype(np.float32)
    first = results[0]
    return Recording(frames, first.outputs[:ticks - 1], padded(first.contacts),
                     padded(first.joint_angles), config.world.step, config,
                     tuple(label for _, _, label in items), tuple(r.fitness for r in results),
                     tuple(r.distances for r in results), items[0][0], grid, elites)


class Playback:
    """The clock: play/pause, speed, scrubbing, follow; runs in its own thread."""

    def __init__(self, scene: CreatureScene, on_tick: Callable[[float, Recording], None],
                 viewers: Callable[[], int] = lambda: 1, fps: float = FPS) -> None:
        self.scene = scene
        self.fps = fps
        self.viewers = viewers
        self.on_tick = on_tick
        self.recording: Recording | None = None
        self.playing = True
        self.speed = 1.0
        self._follow = True
        self.t = 0.0
        self.frames_shown = 0
        self._caption_at = 0.0
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._loop, name="creepture-playback",
                                        daemon=True)

    def start(self) -> None:
        self._thread.start()

    def stop(self) -> None:
        """Stop the clock; once this returns, it sends nothing more to the scene."""
        self._stop.set()
        if self._thread.is_alive() and self._thread is not threading.current_thread():
            self._thread.join(timeout=5.0)

    def show(self, recording: Recording) -> None:
        with self._lock:
            self.scene.set_creatures(recording.config, recording.frames.shape[0],
                                     grid=recording.grid, labels=recording.labels,
                                     elites=recording.elites)
            self.recording = recording
            self.t = min(self.t, recording.seconds)
        self._draw()

    @property
    def follow(self) -> bool:
        return self._follow

    @follow.setter
    def follow(self, on: bool) -> None:
        """Follow the first creature or not, at once: paused, no tick would redraw it."""
        changed, self._follow = on != self._follow, on
        if changed:
            self._draw()

    def seek(self, t: float) -> None:
        with self._lock:
            if self.recording is not None:
                self.t = float(np.clip(t, 0.0, self.recording.seconds))
        self._draw()

    def _draw(self) -> None:
        with self._lock:
            rec, t = self.recording, self.t
            if rec is None:
                return
            now = time.monotonic()
            extras: dict[str, Any] = {}
            if now - self._caption_at > 0.25:  # text and trail: a few times a second
                self._caption_at = now
                head = self.scene.layout.head
                x0 = float(rec.frames[0, 0, head, 0])
                d = float(rec.frames[0, rec.index(t), head, 0]) - x0
                extras = {"caption": f"t = {t:.1f} s  ·  distance {d:.1f}",
                          "trail": rec.trail(t, head)}
            self.scene.pose(rec.frame(t), follow=self.follow, **extras)
            self.frames_shown += 1
        self.on_tick(t, rec)

    def _loop(self) -> None:
        last = deadline = time.perf_counter()
        while not self._stop.is_set():
            period = 1.0 / frame_rate(self.viewers(), self.fps)
            now = time.perf_counter()
            wall, last = now - last, now
            if self.playing and self.recording is not None:
                with self._lock:
                    self.t += wall * self.speed
                    if self.t > self.recording.seconds:
                        self.t = 0.0  # loop
                self._draw()
            # Absolute deadlines: a late frame (the GIL is shared) does not slow the rate.
            deadline = max(deadline + period, time.perf_counter() - period)
            time.sleep(max(0.0, deadline - time.perf_counter()))
