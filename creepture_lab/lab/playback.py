"""Playback: re-simulated recordings of the shown creatures, looped on a clock.

A ``Recording`` is computed off the playback thread (a new best can arrive at any time) and
swapped in whole; the clock thread only indexes frames and hands them to the scene, at
``FPS`` frames a second of wall time, whatever the playback speed.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from ..config import LabConfig
from ..genome import Genome
from ..simulation import simulate
from .scene import CreatureScene

FPS = 40            # playback frames per wall-clock second with a few viewers
FRAME_BUDGET = 160  # frames x connections per second: viser encodes every frame per client
MIN_FPS = 10        # however crowded, playback keeps moving


def frame_rate(connections: int) -> float:
    """Frames per second for this many open connections: 40 up to 4, then a shared budget
    (32 fps for 5, 10 fps from 16), so 20 viewers cost the GA's cores what 4 do."""
    return float(min(FPS, max(MIN_FPS, FRAME_BUDGET / max(connections, 1))))


@dataclass(frozen=True)
class Recording:
    """Frames (lanes, ticks + 1, bodies, 3) and the first lane's CPG outputs (ticks, num)."""

    frames: np.ndarray
    outputs: np.ndarray
    dt: float
    config: LabConfig
    labels: tuple[str, ...]
    fitness: tuple[float, ...]
    distances: tuple[dict[float, float], ...]

    @property
    def seconds(self) -> float:
        return (self.frames.shape[1] - 1) * self.dt

    def frame(self, t: float) -> np.ndarray:
        index = min(int(round(t / self.dt)), self.frames.shape[1] - 1)
        return self.frames[:, index]


def record(genomes: Sequence[Genome], config: LabConfig, seconds: float,
           labels: Sequence[str]) -> Recording:
    """Re-simulate ``genomes`` for ``seconds`` with every pose recorded (same physics, same
    fitness as the engine's evaluation)."""
    times = [t for t in (20.0, 40.0, 60.0) if t <= seconds] or [seconds]
    results = simulate(list(genomes), config, times=times, record=True)
    ticks = round(seconds / config.world.step) + 1
    frames = np.stack([np.concatenate([r.frames, np.repeat(r.frames[-1:], max(
        0, ticks - len(r.frames)), 0)])[:ticks] for r in results])
    return Recording(frames, results[0].outputs[:ticks - 1], config.world.step, config,
                     tuple(labels), tuple(r.fitness for r in results),
                     tuple(r.distances for r in results))


class Playback:
    """The clock: play/pause, speed, scrubbing, follow; runs in its own thread."""

    def __init__(self, scene: CreatureScene, on_tick: Callable[[float, Recording], None],
                 viewers: Callable[[], int] = lambda: 1) -> None:
        self.scene = scene
        self.viewers = viewers
        self.on_tick = on_tick
        self.recording: Recording | None = None
        self.playing = True
        self.speed = 1.0
        self.follow = True
        self.t = 0.0
        self.frames_shown = 0
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._loop, name="creepture-playback",
                                        daemon=True)

    def start(self) -> None:
        self._thread.start()

    def stop(self) -> None:
        self._stop.set()

    def show(self, recording: Recording) -> None:
        with self._lock:
            self.scene.set_creatures(recording.config.body, recording.frames.shape[0])
            self.recording = recording
            self.t = min(self.t, recording.seconds)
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
            self.scene.pose(rec.frame(t), follow=self.follow)
            self.frames_shown += 1
        self.on_tick(t, rec)

    def _loop(self) -> None:
        last = deadline = time.perf_counter()
        while not self._stop.is_set():
            period = 1.0 / frame_rate(self.viewers())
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
