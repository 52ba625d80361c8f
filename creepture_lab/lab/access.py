"""Who may use a lab served beyond this machine: whoever has its token.

On any address other than loopback, ``serve`` requires a token (given, or generated and
printed in the lab's address, ``http://HOST:PORT/?token=...``); ``--token`` on loopback makes
loopback require one too. Every HTTP request and every WebSocket handshake must carry it,
in the query (``?token=``) or in the cookie the lab sets when the page is opened with it:
viser's page builds its WebSocket address from ``window.location`` without the query, so the
browser's WebSocket proves itself with the cookie. The rest is refused with 403, before
viser sees the connection.

Refused rather than read-only, because:

- viser keeps one state for everyone and broadcasts every update to every connection;
  nothing is per visitor, so read-only would still hand every outsider the whole run.
- read-only means telling harmless messages from the rest, message type by message type,
  for every viser release (its own handlers too: a ShareUrlRequest opens a public tunnel);
  a type missed is a hole. One check at the handshake fails closed: an outsider's bytes
  never reach viser's decoder.
- viser's controls act in the page before the server answers: a read-only visitor would see
  sliders move and buttons respond that then do nothing.

Whoever should watch gets the link. The token travels in clear over plain HTTP: TLS and real
accounts belong in a reverse proxy (docs/sharing.md).
"""

from __future__ import annotations

import asyncio
import hmac
import ipaddress
import re
import secrets
from collections.abc import Awaitable, Callable
from urllib.parse import parse_qs, urlsplit

import viser
from websockets.asyncio.server import Server, ServerConnection
from websockets.http11 import Request, Response

from .. import CreeptureError

ENV = "CREEPTURE_LAB_TOKEN"
MIN_LENGTH = 16
_ALLOWED = re.compile(r"[A-Za-z0-9._~-]+")  # URL- and cookie-safe as they are

REFUSED = ("This Creepture Lab needs its access token: open the address creepture-lab "
           "serve printed (it ends in ?token=...).\n")

ProcessRequest = Callable[[ServerConnection, Request],
                          Response | Awaitable[Response | None] | None]


def is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:  # a host name: it may be any interface
        return False


def check_token(token: str, what: str = "the token") -> str:
    """``token`` if it is long enough and URL-safe, else a one-line CreeptureError."""
    if len(token) < MIN_LENGTH:
        raise CreeptureError(f"{what} must be at least {MIN_LENGTH} characters; "
                             f"got {len(token)}")
    if not _ALLOWED.fullmatch(token):
        raise CreeptureError(f"{what} may contain only letters, digits and - . _ ~")
    return token


def resolve_token(host: str, given: str | None = None) -> str | None:
    """The token the lab on ``host`` requires: ``given`` (checked); else a new one unless
    ``host`` is loopback, which without ``given`` stays open as it always was."""
    if given is not None:
        return check_token(given)
    return None if is_loopback(host) else secrets.token_urlsafe(16)


FOREIGN = ("This Creepture Lab takes connections from its own page only (this request "
           "came from another site's).\n")


def same_origin(request: Request) -> bool:
    """No Origin header (a script, a curl), or the page's own: a browser sends the Origin of
    the page that opens a WebSocket, so another site's page cannot steer a lab open in the
    same browser (cross-site WebSocket hijacking). Behind a reverse proxy, the proxy must
    pass the Host header on (Caddy does; nginx: ``proxy_set_header Host $host``)."""
    origin = request.headers.get("Origin")
    if origin is None:
        return True
    host = request.headers.get("Host", "")
    return urlsplit(origin).netloc.lower() == host.lower() != ""


class Gate:
    """Admits a request from the lab's own page (or no page), and, given a ``token``, only
    one that carries it in its query or in this port's cookie."""

    def __init__(self, token: str | None, port: int) -> None:
        self._token = check_token(token).encode() if token is not None else None
        self.cookie = f"creepture_lab_token_{port}"  # cookies ignore ports: one per lab
        self.refused = 0  # requests refused so far

    def _is_token(self, value: str) -> bool:
        assert self._token is not None
        return hmac.compare_digest(value.encode("utf-8", "replace"), self._token)

    def in_query(self, path: str) -> bool:
        return any(self._is_token(v) for v in parse_qs(urlsplit(path).query).get("token", []))

    def in_cookies(self, headers: list[str]) -> bool:
        pairs = (part.strip().partition("=") for h in headers for part in h.split(";"))
        return any(name == self.cookie and self._is_token(value) for name, _, value in pairs)

    def wrap(self, inner: ProcessRequest) -> ProcessRequest:
        """``inner`` (viser's page server) behind the gate; a page opened with the token
        also gets the cookie its WebSocket will need."""
        def process(connection: ServerConnection, request: Request
                    ) -> Response | Awaitable[Response | None] | None:
            if not same_origin(request):
                self.refused += 1
                return connection.respond(403, FOREIGN)
            if self._token is None:
                return inner(connection, request)
            in_query = self.in_query(request.path)
            if not (in_query or self.in_cookies(request.headers.get_all("Cookie"))):
                self.refused += 1
                return connection.respond(403, REFUSED)
            response = inner(connection, request)
            if isinstance(response, Response):
                if in_query:
                    response.headers["Set-Cookie"] = (f"{self.cookie}={self._token.decode()};"
                                                      " Path=/; HttpOnly; SameSite=Strict")
                response.headers["Referrer-Policy"] = "no-referrer"
                response.headers["Cache-Control"] = "no-store"
            return response
        return process


def require(server: viser.ViserServer, token: str | None) -> Gate:
    """Put ``server`` behind a Gate (for ``token``, if given); a CreeptureError if this
    viser's internals are not the ones this was written for (the lab must not start open by
    mistake).

    viser passes its page server to websockets as ``process_request`` and keeps the
    websockets Server only in a local of its serving coroutine; websockets reads
    ``Server.process_request`` at each new connection, so it is replaced there, on viser's
    event loop. Connections accepted before that are dropped (they reconnect through it)."""
    loop = getattr(getattr(server, "_websock_server", None), "_background_event_loop", None)
    gate = Gate(token, server.get_port())

    async def install() -> bool:
        for task in asyncio.all_tasks():
            frame = getattr(task.get_coro(), "cr_frame", None)
            for value in list(frame.f_locals.values()) if frame is not None else ():
                if isinstance(value, Server) and value.process_request is not None:
                    value.process_request = gate.wrap(value.process_request)
                    for connection in list(value.handlers):
                        connection.transport.abort()
                    return True
        return False

    installed = False
    if isinstance(loop, asyncio.AbstractEventLoop):
        installed = asyncio.run_coroutine_threadsafe(install(), loop).result(timeout=30)
    if not installed:
        raise CreeptureError(f"cannot guard the lab's connections with viser "
                             f"{viser.__version__} (this lab was written for 1.1)")
    return gate
