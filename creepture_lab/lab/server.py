"""``creepture-lab serve``: the engine in a background thread, the lab page on viser."""

from __future__ import annotations

import logging
import sys
import threading
from collections.abc import Callable
from pathlib import Path

import viser

from .. import (
    CreeptureError,
    Evolution,
    LabConfig,
    LabRunner,
    check_stop,
    make_evaluator,
    wait_for_stop,
)
from . import access, guard
from .app import Lab
from .playback import FPS

log = logging.getLogger(__name__)


class LabServer:
    """A running lab: viser server, engine thread and page. ``close()`` stops all three."""

    def __init__(self, config: LabConfig, host: str = "127.0.0.1", port: int = 8080,
                 out: str | Path = "runs/lab", workers: int | None = None,
                 scheduler: str | None = None, fps: float = FPS,
                 token: str | None = None, resume: str | Path | None = None,
                 adopt: bool = False) -> None:
        """``token``: what every visitor must bring (see access.py); None leaves the lab
        open, which ``serve`` allows on loopback only. ``resume``: continue that run
        directory; ``adopt``: continue the newest run under ``out`` whatever its config (see
        LabRunner)."""
        if token is not None:
            access.check_token(token)
        evaluator = make_evaluator(workers, scheduler)
        try:
            self.engine = LabRunner(config, evaluator, out, resume=resume, adopt=adopt)
        except BaseException:
            evaluator.close()
            raise
        try:
            self.server = viser.ViserServer(host=host, port=port, label="Creepture Lab",
                                            verbose=False)
        except OSError as exc:
            self.engine.shutdown()
            raise CreeptureError(f"cannot listen on {host}:{port}: {exc.strerror}") from None
        try:  # before the page is built: nothing to see in the moment it is open
            self.gate = access.require(self.server, token)
        except BaseException:
            self.server.stop()
            self.engine.shutdown()
            raise
        self.hostile_log = guard.RateLimitedLog()
        guard.install(self.server, self.hostile_log)
        self.lab = Lab(self.server, self.engine, fps)
        self.engine.start_thread()
        # Start the worker processes now, not at Start: the first generation then costs
        # only its own evaluations.
        threading.Thread(target=evaluator.warm, name="creepture-warm", daemon=True).start()
        self.url = f"http://{host}:{self.server.get_port()}"
        if token is not None:
            self.url += f"/?token={token}"

    def close(self) -> None:
        self.lab.close()
        self.engine.shutdown()
        self.server.stop()


def host_warning(host: str) -> str | None:
    """The warning for a host other than loopback: the token travels in clear."""
    if access.is_loopback(host):
        return None
    return (f"warning: listening on {host}: only visitors with the token in the address "
            "below get in, but plain HTTP shows it to anyone on the way; TLS belongs in a "
            "reverse proxy (docs/sharing.md)")


def serve(config: LabConfig, host: str = "127.0.0.1", port: int = 8080,
          out: str | Path = "runs/lab", workers: int | None = None,
          scheduler: str | None = None, start: bool = False,
          on_stop: Callable[[str], None] | None = None, fps: float = FPS,
          token: str | None = None, resume: str | Path | None = None,
          adopt: bool = False, changes: LabConfig | None = None) -> int:
    """Run the lab until stopped; ``on_stop`` gets one line saying how to continue (a
    command that continues this very run). ``token``: see access.resolve_token (beyond
    loopback, one is made up if not given). ``changes``: a config to apply to a resumed
    run from its next generation (recorded as coming from the resume)."""
    if not 0 <= port <= 65535:
        raise CreeptureError(f"--port must be in [0, 65535]; got {port}")
    token = access.resolve_token(host, token)
    warning = host_warning(host)
    if warning:
        print(warning, file=sys.stderr)
    lab = LabServer(config, host, port, out, workers, scheduler, fps, token, resume, adopt)
    ev = lab.engine.evolution
    if changes is not None and lab.engine.resumed:
        lab.engine.load_config(changes, source="resume")
    how = f"continuing {ev.out} at generation {ev.generation + 1}" if lab.engine.resumed \
        else f"run directory {ev.out}"
    print(f"Creepture Lab at {lab.url} ({how}); Ctrl-C to stop", flush=True)
    if start:
        lab.engine.start()
    try:
        wait_for_stop()  # a stop (stop_on_signals) ends the wait at once
    except KeyboardInterrupt:  # no stop_on_signals: Ctrl-C as Python has it
        pass
    finally:
        running = lab.engine.status.state == "running"
        say = on_stop or (lambda line: None)
        # said before closing as well: a close slower than the stop's deadline (a loaded
        # machine) is finished by force, with the line said last
        say(continue_line(lab.engine.evolution, running, port))
        lab.close()
        say(continue_line(lab.engine.evolution, running, port))  # the last commit's generation
    check_stop()
    return 0


def continue_line(ev: Evolution, running: bool, port: int) -> str:
    """What serve prints on a stop: the command that continues this run, as it was."""
    flags = (" --start" if running else "") + (f" --port {port}" if port != 8080 else "")
    if ev.generation == 0 or ev.out is None:  # nothing to resume: the lab starts it afresh
        return (f"{ev.out} holds no generation yet; start it with: creepture-lab serve --out "
                f"{ev.out.parent if ev.out is not None else '...'}{flags}")
    return (f"{ev.out} holds generation {ev.generation}; continue it with: "
            f"creepture-lab serve --resume {ev.out}{flags}")
