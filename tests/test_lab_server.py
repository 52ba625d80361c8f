"""The lab server under raw WebSocket clients: a modified client sending hostile values, and
20 clients at once (some vanishing mid-download) while the GA evolves."""

from __future__ import annotations

import json
import subprocess
import sys
import threading
from pathlib import Path

import msgspec
import pytest
import viser
import zstandard
from conftest import free_port, wait_until
from websockets.sync.client import connect

from creepture_lab.lab.server import LabServer
from creepture_lab.lab.settings_panel import number_text, value_of
from creepture_lab.model.config import LabConfig

PROTOCOL = f"viser-v{viser.__version__}"


class RawClient:
    """A WebSocket client that speaks just enough of viser's protocol: it counts and keeps
    what arrives, and can send a GUI update as a (modified) browser would."""

    def __init__(self, url: str) -> None:
        self.ws = connect(url.replace("http", "ws"), subprotocols=[PROTOCOL],
                          max_size=None, open_timeout=20)
        self.messages = 0
        self.chunks: list[bytes] = []
        self._thread = threading.Thread(target=self._read, daemon=True)
        self._thread.start()

    def _read(self) -> None:
        try:
            for data in self.ws:
                self.messages += 1
                self.chunks.append(data if isinstance(data, bytes) else data.encode())
        except Exception:
            pass

    def texts(self) -> str:
        """Everything received so far, decoded (viser sends zstd-compressed msgpack)."""
        out = []
        for data in self.chunks:
            inner_len = int.from_bytes(data[:8], "little")
            size = int.from_bytes(data[8:16], "little")
            inner = zstandard.ZstdDecompressor().decompress(data[16:16 + size],
                                                             max_output_size=inner_len)
            out.append(repr(msgspec.msgpack.decode(inner)["messages"]))
        return "".join(out)

    def register(self) -> None:
        """Send a camera message: viser counts a connection as a client after its first."""
        self.ws.send(msgspec.msgpack.encode({
            "type": "ViewerCameraMessage", "wxyz": (1.0, 0.0, 0.0, 0.0),
            "position": (0.0, -30.0, 9.0), "fov": 1.0, "near": 0.01, "far": 1000.0,
            "image_height": 600, "image_width": 800, "look_at": (0.0, 0.0, 0.0),
            "up_direction": (0.0, 0.0, 1.0)}))

    def send_value(self, uuid: str, value) -> None:
        self.ws.send(msgspec.msgpack.encode({"type": "GuiUpdateMessage", "uuid": uuid,
                                             "updates": {"value": value}}))

    def submit(self, form_uuid: str) -> None:
        """Commit a form, as Enter in one of its boxes does."""
        self.ws.send(msgspec.msgpack.encode({"type": "GuiFormSubmitMessage",
                                             "uuid": form_uuid}))

    def close(self) -> None:
        try:
            self.ws.close()
        except Exception:
            pass


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    # enough generations that the load test never sees the run finish
    config = LabConfig().with_overrides({"ga.generations": 2000, "body.segments": 2,
                                         "fitness.seconds": 5.0})
    server = LabServer(config, port=free_port(), out=tmp_path_factory.mktemp("lab"),
                       workers=2)
    yield server
    server.close()


HOSTILE = [
    ("cpg.tau", 1e9), ("cpg.tau", -1.0), ("cpg.beta", float("nan")), ("cpg.m1", float("inf")),
    ("ga.population", 10**9), ("ga.population", 2.5), ("ga.elites", 500),
    ("ga.mutation_rate", 7.0), ("fitness.seconds", 1e6), ("body.segments", 10**6),
    ("ga.crossover", "sideways"), ("fitness.distance", "teleport"),
]


def test_hostile_values_from_a_modified_client_are_refused(lab):
    client = RawClient(lab.url)
    try:
        wait_until(lambda: client.messages >= 1)  # the page's initial state
        client.register()
        wait_until(lambda: len(lab.server.get_clients()) >= 1)
        before = lab.engine.pending_config()
        settings = lab.lab.settings
        for key, value in HOSTILE:
            client.send_value(settings.handles[key]._impl.uuid, value)
            if key in settings.fields:  # a draft until committed (Enter, or leaving the box)
                client.submit(settings.fields[key].form._impl.uuid)
        # one notification per refusal that reaches the lab (viser drops the values it
        # cannot cast to the control's type, without a word)
        wait_until(lambda: client.texts().count("Setting refused") >= 8, 60,
                   what="the refusals")
        assert lab.engine.pending_config() == before
        for key, _ in HOSTILE:
            value = value_of(before, key)
            shown = number_text(value) if settings.controls[key].kind == "number" else value
            wait_until(lambda key=key, shown=shown: settings.handles[key].value == shown, 20,
                       what=f"{key} shown as before")
        # playback controls: a length of a billion seconds, a NaN scrub, an unknown speed
        pb = lab.lab.playback
        for handle, value in ((pb.length, "1000000000 s"), (pb.scrubber, float("nan")),
                              (pb.speed, "99x"), (pb.show_k, 10**6), (pb.show_mode, "nope"),
                              (pb.fps, 1000),
                              (lab.lab.population.member, "#1000"),
                              (lab.lab.settings.preset, "mine")):
            client.send_value(handle._impl.uuid, value)
        client.submit(pb.show_k._impl.parent_container_id)
        wait_until(lambda: client.texts().count("Value refused") >= 5, 60,
                   what="the playback refusals")
        wait_until(lambda: pb.show_k.value == 4, 20, what="Top K shown as before")
        assert pb.length.value == "20 s" and pb.speed.value == "1x"
        assert pb.fps.value == 30 and pb.playback.fps == 30.0
        assert pb.playback.speed == 1.0 and pb.show_k.value == 4
        assert pb.show_mode.value == "best so far"
    finally:
        client.close()


class Swarm:
    """``clients`` raw WebSocket clients in their own process (tests/swarm.py)."""

    def __init__(self, url: str, clients: int, status: Path) -> None:
        self.status = status
        self.proc = subprocess.Popen(
            [sys.executable, str(Path(__file__).with_name("swarm.py")),
             url.replace("http", "ws"), str(clients), str(status)],
            stdin=subprocess.PIPE, text=True)

    def read(self) -> dict:
        try:
            return json.loads(self.status.read_text())
        except (FileNotFoundError, json.JSONDecodeError):
            return {"counts": [], "ages": [], "errors": []}

    def vanish(self, k: int) -> None:
        self.proc.stdin.write(f"vanish {k}\n")
        self.proc.stdin.flush()

    def close(self) -> None:
        self.proc.stdin.close()
        try:
            self.proc.wait(10)
        except subprocess.TimeoutExpired:
            self.proc.kill()


def test_twenty_clients_all_keep_receiving_while_the_ga_runs(lab, tmp_path):
    """20 clients at once, half of them vanishing mid-download: the others keep receiving,
    nobody sees an error, the GA keeps evolving. How much the crowd costs the GA is a
    measurement (docs/measure/lab_throughput.py), not a test."""
    lab.engine.start()
    wait_until(lambda: lab.engine.status.generation >= 2, 60, what="two generations")
    swarm = Swarm(lab.url, 20, tmp_path / "swarm.json")
    try:
        wait_until(lambda: min(swarm.read()["counts"] or [0]) > 5, 60, what="20 clients")
        assert lab.lab.connections() == 20
        generation = lab.engine.status.generation
        wait_until(lambda: lab.engine.status.generation >= generation + 2, 120,
                   what="two generations with 20 clients")
        # half of them vanish while a 3 MB download is being sent to everyone
        lab.server.send_file_download("big.bin", bytes(3 * 1024 * 1024))
        swarm.vanish(10)
        counts = swarm.read()["counts"][10:]
        generation = lab.engine.status.generation
        wait_until(lambda: all(c > before + 50 for c, before in
                               zip(swarm.read()["counts"][10:], counts)), 120,
                   what="every remaining client to receive 50 more updates")
        wait_until(lambda: lab.engine.status.generation >= generation + 1, 120,
                   what="a generation after the download")
        state = swarm.read()
        assert not state["errors"], state["errors"]
        assert lab.engine.status.state == "running"
    finally:
        swarm.close()
    wait_until(lambda: lab.lab.connections() == 0, 30, what="the clients to go")
    lab.engine.pause()


def test_loopback_by_default_and_a_warning_otherwise(lab):
    from creepture_lab.cli.main import build_parser
    from creepture_lab.lab.server import host_warning

    assert build_parser().parse_args(["serve"]).host == "127.0.0.1"
    assert lab.url.startswith("http://127.0.0.1:")
    assert host_warning("127.0.0.1") is None and host_warning("localhost") is None
    assert "token" in host_warning("0.0.0.0")  # the rest: tests/test_lab_token.py


def test_closing_leaves_no_lab_thread_that_could_still_draw(tmp_path):
    # seen in CI: a SIGHUP to serve, then viser's "Queued a BatchedMeshesMessage on a closed
    # connection" on stderr after the lab's last words: the playback had drawn a recording
    # after the server stopped
    config = LabConfig().with_overrides({"body.segments": 2, "fitness.seconds": 5.0})
    server = LabServer(config, port=free_port(), out=tmp_path, workers=1)
    try:
        panel = server.lab.playback
        panel.refresh()  # a recording on its way as the lab closes
        server.lab.close()  # the panels, before the engine and the server go
        assert not panel._recorder.is_alive() and not panel.playback._thread.is_alive()
    finally:
        server.close()

