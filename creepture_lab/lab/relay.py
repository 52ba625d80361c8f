"""Engine events to the lab's panels, on a thread of their own and at a rate a page can draw.

The engine emits on its own thread after every chunk (``status``) and every generation
(``generation``, ``population``, ``best``). Handing those to the panels there made the GA
wait for every page update, and each update costs every open page a render: a small run
makes several generations a second, and a software-rendered page spent half a core redrawing
them. So events are queued; the frequent kinds are coalesced (a newer payload replaces one
not yet delivered) and delivered at most once every ``every`` seconds, the first at once;
the others (``reset``, ``config``, ``favourites``, ``error``) are delivered as soon as the
relay gets to them, after whatever was queued before them.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable
from typing import Any

log = logging.getLogger(__name__)

FREQUENT = frozenset({"status", "generation", "population", "best"})
EVERY = 0.5  # s between deliveries of the frequent events


class EventRelay:
    """Call it with (event, payload) from any thread; ``deliver`` runs on the relay's."""

    def __init__(self, deliver: Callable[[str, Any], None], every: float = EVERY) -> None:
        self._deliver, self._every = deliver, every
        self._queue: list[list[Any]] = []  # [event, payload], in arrival order
        self._ready = threading.Condition()
        self._closed = False
        self._busy = False  # a batch is being delivered
        self._thread = threading.Thread(target=self._run, name="lab-events", daemon=True)
        self._thread.start()

    def __call__(self, event: str, payload: Any) -> None:
        with self._ready:
            if event in FREQUENT:
                for item in self._queue:
                    if item[0] == event:
                        item[1] = payload  # the latest wins; its place in line is kept
                        return
            self._queue.append([event, payload])
            self._ready.notify()

    def flush(self, timeout: float = 10.0) -> bool:
        """Wait until everything queued so far has been delivered (for tests and close)."""
        end = time.monotonic() + timeout
        with self._ready:
            while (self._queue or self._busy) and not self._closed:
                left = end - time.monotonic()
                if left <= 0:
                    return False
                self._ready.wait(min(left, 0.05))
        return True

    def close(self) -> None:
        with self._ready:
            self._closed = True
            self._ready.notify_all()
        self._thread.join(timeout=5.0)

    def _urgent(self) -> bool:
        return any(item[0] not in FREQUENT for item in self._queue)

    def _run(self) -> None:
        while True:
            with self._ready:
                self._ready.wait_for(lambda: self._queue or self._closed)
                if self._closed:
                    return
                batch, self._queue, self._busy = self._queue, [], True
            for event, payload in batch:
                try:
                    self._deliver(event, payload)
                except Exception:  # the relay must outlive any panel's trouble
                    log.exception("delivering %s failed", event)
            with self._ready:
                self._busy = False
                self._ready.notify_all()
                if all(event in FREQUENT for event, _ in batch):
                    # the page has just been given something to draw: let it
                    self._ready.wait_for(lambda: self._urgent() or self._closed, self._every)
