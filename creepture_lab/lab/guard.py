"""Hostile clients: a connection that sends what viser cannot decode (random bytes, a text
frame, a message of the wrong shape) is dropped, with one line in the log for it; the lines
are rate-limited, so a client cannot fill the log. Without this, viser prints a full
traceback per malformed message.

viser decodes messages in ``viser.infra._infra._message_consumer`` (looked up at each new
connection) and runs their handlers in tasks on its event loop; both are wrapped here. The
wrapper keeps viser's own behaviour for every message it can decode.
"""

from __future__ import annotations

import asyncio
import logging
import threading
import time
from collections.abc import Callable
from typing import Any

import viser

log = logging.getLogger("creepture_lab.lab")

LINES_PER_MINUTE = 10


class RateLimitedLog:
    """At most ``per_minute`` lines a minute; the rest are counted and summarised."""

    def __init__(self, per_minute: int = LINES_PER_MINUTE) -> None:
        self.per_minute = per_minute
        self._times: list[float] = []
        self._dropped = 0
        self._lock = threading.Lock()
        self.lines = 0  # what was actually written (for tests)
        self.calls = 0  # every line asked for, written or not

    def __call__(self, text: str) -> None:
        now = time.monotonic()
        with self._lock:
            self.calls += 1
            self._times = [t for t in self._times if now - t < 60.0]
            if len(self._times) >= self.per_minute:
                self._dropped += 1
                return
            self._times.append(now)
            extra = f" ({self._dropped} more not shown)" if self._dropped else ""
            self._dropped = 0
            self.lines += 1
        log.warning("%s%s", text, extra)


# viser opens a public share.viser.studio tunnel on any client's request, whether or not
# the page shows the button: the lab is shared only as docs/sharing.md says.
REFUSED = ("ShareUrlRequest",)


# Who to tell, by the port a connection came in on: viser's consumer is one function for
# every server in the process (two labs, or a test module's several, each keep their own).
_SAYERS: dict[int, Callable[[str], None]] = {}


def _sayer(websocket: Any) -> Callable[[str], None]:
    address = getattr(websocket, "local_address", None)
    port = address[1] if isinstance(address, tuple) and len(address) > 1 else None
    return _SAYERS.get(port, log.warning) if port is not None else log.warning


def install(server: viser.ViserServer, say: Callable[[str], None]) -> bool:
    """Guard ``server``'s connections; False if this viser's internals are not the ones
    this was written for (then viser's own handling stays)."""
    _SAYERS[server.get_port()] = say
    try:
        from viser.infra import _infra
    except ImportError:
        return False
    original = getattr(_infra, "_message_consumer", None)
    if original is None:
        return False
    if not getattr(original, "_creepture_guard", False):
        async def consumer(websocket: Any, handle_message: Callable[[Any], None],
                           message_class: Any) -> None:
            reported = False
            while True:
                raw = await websocket.recv()  # raises ConnectionClosed once it is closed
                try:
                    if not isinstance(raw, bytes):
                        raise TypeError("a text frame")
                    message = message_class.deserialize(raw)
                except Exception as exc:  # anything a client can send must not crash us
                    if not reported:
                        reported = True
                        peer = getattr(websocket, "remote_address", None)
                        _sayer(websocket)(f"dropped a connection from {peer} that sent a "
                                          f"malformed message ({type(exc).__name__})")
                    await websocket.close(code=1008, reason="malformed message")
                    continue
                if type(message).__name__ in REFUSED:
                    _sayer(websocket)(f"refused a {type(message).__name__} from a client: "
                                      "the lab is never tunnelled to a public address")
                    continue
                handle_message(message)

        consumer._creepture_guard = True  # type: ignore[attr-defined]
        _infra._message_consumer = consumer

    loop = getattr(getattr(server, "_websock_server", None), "_background_event_loop", None)
    if isinstance(loop, asyncio.AbstractEventLoop):
        def on_task_error(loop: asyncio.AbstractEventLoop, context: dict[str, Any]) -> None:
            exc = context.get("exception")
            say(f"ignored a message a client sent that could not be handled "
                f"({type(exc).__name__ if exc else context.get('message', '?')})")

        loop.call_soon_threadsafe(loop.set_exception_handler, on_task_error)
    return True
