"""Sharing a lab with its token (creepture_lab/lab/access.py): the policy as unit tests, the
CLI, then two small labs on loopback, one started with a token and one without, through raw
HTTP and WebSocket clients and headless Chromium.

The tests that use the labs are marked ``browser`` (those that need no Chromium too): under
pytest-xdist they then run in the browser group's process, which makes the labs once.
"""

from __future__ import annotations

import base64
import os
import re
import signal
import socket
import subprocess
import sys
import threading
import urllib.error
import urllib.request
from contextlib import contextmanager
from pathlib import Path

import msgspec
import pytest
import viser
from conftest import ROOT, assert_clean_error, free_port, run_cli, wait_until
from websockets.exceptions import InvalidStatus
from websockets.sync.client import connect

from creepture_lab.errors import CreeptureError
from creepture_lab.lab.access import ENV, Gate, check_token, require, resolve_token
from creepture_lab.lab.server import LabServer, host_warning
from creepture_lab.model.config import LabConfig

CHROMIUM = "/usr/bin/chromium"
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]
PROTOCOL = f"viser-v{viser.__version__}"
TOKEN = "team-token-0123456789"
GENERATION = re.compile(r"generation\s+\d+\s*/\s*3")


# --- the policy ---------------------------------------------------------------------------

@pytest.mark.parametrize("host", ["127.0.0.1", "localhost", "::1", "127.0.0.2"])
def test_loopback_needs_no_token_unless_given_one(host):
    assert resolve_token(host) is None and host_warning(host) is None
    assert resolve_token(host, TOKEN) == TOKEN


@pytest.mark.parametrize("host", ["0.0.0.0", "::", "192.168.1.20", "lab.example.org"])
def test_any_other_host_gets_a_new_token_or_the_given_one(host):
    first, second = resolve_token(host), resolve_token(host)
    assert first is not None and second is not None and first != second
    assert check_token(first) == first and len(first) >= 20
    assert resolve_token(host, TOKEN) == TOKEN
    warning = host_warning(host)
    assert warning is not None and "token" in warning and "TLS" in warning
    assert "reverse proxy" in warning and "no authentication" not in warning


@pytest.mark.parametrize("bad, says", [("", "at least 16 characters; got 0"),
                                       ("x" * 15, "at least 16 characters; got 15"),
                                       ("0123456789abcdef ", "only letters, digits"),
                                       ("0123456789abcdef;x=1", "only letters, digits"),
                                       ("0123456789abcdéf", "only letters, digits")])
def test_a_short_or_unsafe_token_is_refused(bad, says):
    for host in ("127.0.0.1", "0.0.0.0"):
        with pytest.raises(CreeptureError, match=says):
            resolve_token(host, bad)


def test_the_gate_reads_the_query_and_its_own_port_s_cookie():
    gate = Gate(TOKEN, 8080)
    assert gate.in_query(f"/?token={TOKEN}") and gate.in_query(f"/a?x=1&token={TOKEN}")
    for path in ("/", f"/?token={TOKEN}x", f"/?token={TOKEN[:-1]}", f"/?tok={TOKEN}",
                 f"/{TOKEN}"):
        assert not gate.in_query(path), path
    assert gate.in_cookies([f"a=b; creepture_lab_token_8080={TOKEN}"])
    assert gate.in_cookies(["a=b", f"creepture_lab_token_8080={TOKEN}"])
    for cookies in ([], [f"creepture_lab_token_8081={TOKEN}"], [f"token={TOKEN}"],
                    [f"creepture_lab_token_8080={TOKEN[:-1]}"], ["creepture_lab_token_8080"]):
        assert not gate.in_cookies(cookies), cookies


def test_a_lab_that_cannot_be_gated_does_not_start():
    class Unknown:  # a viser whose insides are not the ones access.py was written for
        def get_port(self) -> int:
            return 8080

    with pytest.raises(CreeptureError, match="cannot guard the lab's connections"):
        require(Unknown(), TOKEN)  # type: ignore[arg-type]


# --- the command line ---------------------------------------------------------------------

def test_serve_refuses_a_bad_token_in_one_line():
    assert_clean_error(run_cli("serve", "--token", "short"), "--token", "at least 16")
    env = {**os.environ, ENV: "not a token at all"}
    proc = subprocess.run([sys.executable, "-m", "creepture_lab", "serve"], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=120)
    assert_clean_error(proc, ENV, "only letters")
    help_text = run_cli("serve", "--help").stdout
    assert "--token" in help_text and ENV in help_text


def test_serve_takes_the_token_from_the_environment_and_prints_it(tmp_path):
    port = free_port()
    with open(tmp_path / "stderr", "w+") as err:
        proc = subprocess.Popen([sys.executable, "-m", "creepture_lab", "serve", "--port",
                                 str(port), "--workers", "1", "--out", str(tmp_path / "runs")],
                                cwd=ROOT, env={**os.environ, ENV: TOKEN}, text=True,
                                stdout=subprocess.PIPE, stderr=err)
        lines: list[str] = []
        threading.Thread(target=lambda: [lines.append(line) for line in proc.stdout],
                         daemon=True).start()
        try:
            line = wait_until(lambda: next((x for x in lines if x.startswith("Creepture Lab")),
                                           None) or proc.poll() is not None, 120,
                              what="the lab's address")
            assert isinstance(line, str), f"serve exited early: {lines}"
            assert f"at http://127.0.0.1:{port}/?token={TOKEN} " in line, line
            assert _get(f"http://127.0.0.1:{port}/")[0] == 403
            assert _get(f"http://127.0.0.1:{port}/?token={TOKEN}")[0] == 200
        finally:
            proc.send_signal(signal.SIGINT)
            proc.wait(timeout=30)
        err.seek(0)
        said = err.read()
    assert proc.returncode == 130 and "warning" not in said and TOKEN not in said, said


# --- two labs on loopback -----------------------------------------------------------------

# 12 creatures, a 2 s window, evaluated in the engine's thread: a generation in well under
# a second
CONFIG = LabConfig().with_overrides({"body.segments": 2, "ga.population": 12, "ga.elites": 3,
                                     "ga.generations": 3, "fitness.seconds": 2.0})


def _lab(out: Path, token: str | None) -> LabServer:
    lab = LabServer(CONFIG, host="127.0.0.1", port=free_port(), out=out, workers=1, fps=10,
                    token=token)
    lab.lab.playback.playing.value = False  # no page renders without a pause
    lab.lab.playback.playback.playing = False
    return lab


@pytest.fixture(scope="module")
def token_lab(tmp_path_factory):
    lab = _lab(tmp_path_factory.mktemp("token-lab"), TOKEN)
    yield lab
    lab.close()


@pytest.fixture(scope="module")
def open_lab(tmp_path_factory):
    lab = _lab(tmp_path_factory.mktemp("open-lab"), None)
    yield lab
    lab.close()


def _get(url: str, cookie: str | None = None) -> tuple[int, dict[str, str], str]:
    request = urllib.request.Request(url, headers={"Cookie": cookie} if cookie else {})
    try:
        with urllib.request.urlopen(request, timeout=30) as r:
            return r.status, dict(r.headers), r.read(200).decode(errors="replace")
    except urllib.error.HTTPError as e:
        return e.code, dict(e.headers), e.read().decode()


def _plain(lab) -> str:
    return f"http://127.0.0.1:{lab.server.get_port()}/"


def _untouched(lab) -> None:
    """Nothing a visitor could change has changed, and nobody is connected."""
    assert lab.engine.status.state == "idle" and lab.engine.status.generation == 0
    assert lab.engine.pending_config() == CONFIG and not lab.engine.received
    assert lab.lab.connections() == 0


@pytest.mark.browser
def test_http_without_the_token_is_refused(token_lab):
    assert token_lab.url == f"{_plain(token_lab)}?token={TOKEN}"
    for url, cookie in ((_plain(token_lab), None), (_plain(token_lab) + "?token=x", None),
                        (_plain(token_lab) + f"?token={TOKEN}z", None),
                        (_plain(token_lab), f"{token_lab.gate.cookie}={TOKEN}0"),
                        (_plain(token_lab) + "index.html", None)):
        status, _, body = _get(url, cookie)
        assert status == 403 and "needs its access token" in body, (url, cookie)
    status, headers, body = _get(token_lab.url)
    assert status == 200 and "<html" in body
    assert headers["Set-Cookie"] == (f"{token_lab.gate.cookie}={TOKEN}; Path=/; HttpOnly; "
                                     "SameSite=Strict")
    assert headers["Referrer-Policy"] == "no-referrer"
    status, headers, _ = _get(_plain(token_lab), f"x=1; {token_lab.gate.cookie}={TOKEN}")
    assert status == 200 and "Set-Cookie" not in headers
    _untouched(token_lab)


def _frame(payload: bytes) -> bytes:
    """A masked binary WebSocket frame, as a client sends it."""
    mask = os.urandom(4)
    n = len(payload)
    length = bytes([0x80 | n]) if n < 126 else bytes([0x80 | 126]) + n.to_bytes(2, "big")
    return b"\x82" + length + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(payload))


@contextmanager
def _barge_in(lab, path: str, messages: list[dict], origin: str | None = None):
    """A handshake with GUI messages sent straight after it, before any answer (what a
    hostile client can do): yields the response's status line and the socket. ``origin``:
    the page the handshake says it comes from, as a browser sends it."""
    key = base64.b64encode(os.urandom(16)).decode()
    port = lab.server.get_port()
    sent_from = f"Origin: {origin}\r\n" if origin else ""
    request = (f"GET {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n{sent_from}"
               f"Upgrade: websocket\r\n"
               f"Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\n"
               f"Sec-WebSocket-Version: 13\r\nSec-WebSocket-Protocol: {PROTOCOL}\r\n\r\n")
    with socket.create_connection(("127.0.0.1", port), timeout=30) as s:
        s.sendall(request.encode() + b"".join(_frame(msgspec.msgpack.encode(m))
                                              for m in messages))
        yield s.recv(4096).split(b"\r\n")[0], s


def _closed(s: socket.socket) -> bool:
    try:
        return s.recv(4096) == b""
    except ConnectionResetError:
        return True


def _camera() -> dict:
    return {"type": "ViewerCameraMessage", "wxyz": (1.0, 0.0, 0.0, 0.0),
            "position": (0.0, -30.0, 9.0), "fov": 1.0, "near": 0.01, "far": 1000.0,
            "image_height": 600, "image_width": 800, "look_at": (0.0, 0.0, 0.0),
            "up_direction": (0.0, 0.0, 1.0)}


def _update(handle, value) -> dict:
    return {"type": "GuiUpdateMessage", "uuid": handle._impl.uuid, "updates": {"value": value}}


def _set(handle, value) -> list[dict]:
    """A setting typed and committed (the Settings boxes apply a value on Enter)."""
    return [_update(handle, value),
            {"type": "GuiFormSubmitMessage", "uuid": handle._impl.parent_container_id}]


@pytest.mark.browser
def test_a_websocket_without_the_token_cannot_change_anything(token_lab):
    start = token_lab.lab.run.primary
    assert start.label == "Start"
    rate = token_lab.lab.settings.handles["ga.mutation_rate"]
    ws = f"ws://127.0.0.1:{token_lab.server.get_port()}/"
    for headers in ({}, {"Cookie": f"{token_lab.gate.cookie}=wrong-{TOKEN}"}):
        with pytest.raises(InvalidStatus) as refused:
            connect(ws, subprotocols=[PROTOCOL], additional_headers=headers, open_timeout=20)
        assert refused.value.response.status_code == 403
    # Start and a setting, sent right behind the handshake: the connection is closed
    # unread, so they never reach viser
    with _barge_in(token_lab, "/", [_camera(), _update(start, True),
                                    *_set(rate, 0.31)]) as (status, s):
        assert status == b"HTTP/1.1 403 Forbidden"
        wait_until(lambda: _closed(s), 30, what="the server to close")
    _untouched(token_lab)
    # the same with the token: the setting arrives (so the refusal above was no accident)
    with _barge_in(token_lab, f"/?token={TOKEN}", [_camera(), *_set(rate, 0.07)]) as (status,
                                                                                        _):
        assert status == b"HTTP/1.1 101 Switching Protocols"
        wait_until(lambda: [v for _, k, v in token_lab.engine.received
                            if k == "ga.mutation_rate"] == [0.07], 30,
                   what="the setting from the admitted client")
    assert token_lab.engine.status.state == "idle"
    assert token_lab.engine.pending_config().ga.mutation_rate == 0.07
    rate.value = CONFIG.ga.mutation_rate  # back as it was, for what follows
    token_lab.engine.propose("ga.mutation_rate", CONFIG.ga.mutation_rate)
    token_lab.engine.received.clear()
    # and the cookie the page gets admits a WebSocket
    with connect(ws, subprotocols=[PROTOCOL], open_timeout=20,
                 additional_headers={"Cookie": f"{token_lab.gate.cookie}={TOKEN}"}) as c:
        assert isinstance(c.recv(timeout=20), bytes)
    wait_until(lambda: token_lab.lab.connections() == 0, 30, what="the clients to go")


@pytest.fixture(scope="module")
def browser():
    if not Path(CHROMIUM).exists() or os.environ.get("CREEPTURE_SKIP_BROWSER"):
        pytest.skip(f"{CHROMIUM} not installed")
    playwright_api = pytest.importorskip("playwright.sync_api")
    with playwright_api.sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=ARGS)
        yield browser
        browser.close()


@pytest.mark.browser
def test_a_browser_without_the_token_is_refused(token_lab, open_lab, browser):
    context = browser.new_context()  # its own cookies: none
    try:
        page = context.new_page()
        for url in (_plain(token_lab), _plain(token_lab) + "?token=not-the-right-token"):
            assert page.goto(url).status == 403
            assert "needs its access token" in page.locator("body").inner_text()
            assert page.locator("canvas").count() == 0
        # viser's own page (from the open lab) sent to the token lab's WebSocket: it keeps
        # trying, and every try is refused at the handshake
        refused = token_lab.gate.refused
        page.goto(f"{open_lab.url}/?websocket=ws://127.0.0.1:{token_lab.server.get_port()}")
        wait_until(lambda: token_lab.gate.refused >= refused + 2, 60,
                   what="the page's WebSocket to be refused twice")
        assert page.get_by_text(GENERATION).count() == 0  # no lab controls to use
        assert page.get_by_role("button", name="Start", exact=True).count() == 0
    finally:
        context.close()
    _untouched(token_lab)
    assert open_lab.lab.connections() == 0


@pytest.mark.browser
def test_a_browser_with_the_token_has_full_control(token_lab, browser):
    context = browser.new_context()
    try:
        page = context.new_page()
        assert page.goto(token_lab.url).status == 200
        page.get_by_text(GENERATION).first.wait_for(timeout=60_000)
        # the page's WebSocket address drops the query: the cookie let it in
        cookie = next(c for c in context.cookies() if c["name"] == token_lab.gate.cookie)
        assert cookie["value"] == TOKEN and cookie["httpOnly"]
        assert cookie["sameSite"] == "Strict"
        # (a software-rendered page can be busy compiling its shaders for 10-20 s)
        page.get_by_role("button", name="Start", exact=True).click(timeout=120_000)
        wait_until(lambda: token_lab.engine.status.state == "finished", 60,
                   what="the run's 3 generations")
        history = Path(token_lab.engine.status.run) / "history.csv"
        assert len(history.read_text().splitlines()) == 1 + 3
    finally:
        context.close()


@pytest.mark.browser
def test_loopback_without_a_token_is_as_before(open_lab, browser):
    port = open_lab.server.get_port()
    assert open_lab.url == f"http://127.0.0.1:{port}"
    status, headers, _ = _get(open_lab.url)
    assert status == 200 and "Set-Cookie" not in headers
    rate = open_lab.lab.settings.handles["ga.mutation_rate"]
    # another site's page, open in the same browser, cannot steer it (its handshake says
    # where it comes from)
    before = open_lab.engine.pending_config()
    with _barge_in(open_lab, "/", [_camera(), *_set(rate, 0.08)],
                   origin="https://elsewhere.example") as (status, s):
        assert status == b"HTTP/1.1 403 Forbidden" and _closed(s)
    assert open_lab.engine.pending_config() == before
    # any client of its own steers it, as before: a script, or the lab's own page
    with _barge_in(open_lab, "/", [_camera(), *_set(rate, 0.07)]) as (status, _):
        assert status == b"HTTP/1.1 101 Switching Protocols"
        wait_until(lambda: open_lab.engine.pending_config().ga.mutation_rate == 0.07, 30,
                   what="the setting")
    with _barge_in(open_lab, "/", [_camera(), *_set(rate, 0.06)],
                   origin=f"http://127.0.0.1:{port}") as (status, _):
        assert status == b"HTTP/1.1 101 Switching Protocols"
        wait_until(lambda: open_lab.engine.pending_config().ga.mutation_rate == 0.06, 30,
                   what="the setting from the lab's own page")
    # nor can its own open a public tunnel (viser would, on any client's request)
    said = open_lab.hostile_log.calls  # (counted: the log may be at its rate limit)
    with _barge_in(open_lab, "/", [_camera(), {"type": "ShareUrlRequest"}]) as (status, _):
        assert status == b"HTTP/1.1 101 Switching Protocols"
        wait_until(lambda: open_lab.hostile_log.calls > said, 30, what="the refusal")
    assert getattr(open_lab.server, "_share_tunnel", None) is None
    context = browser.new_context()
    try:
        page = context.new_page()
        assert page.goto(open_lab.url).status == 200
        page.get_by_text(GENERATION).first.wait_for(timeout=60_000)
        wait_until(lambda: len(open_lab.server.get_clients()) == 1, 60, what="the page")
        assert not context.cookies()
    finally:
        context.close()
