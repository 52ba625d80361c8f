"""The ``creepture-lab`` command. Every error a user can cause prints one line
``error: ...`` on stderr and exits 2. SIGINT (Ctrl-C), SIGTERM and SIGHUP stop it within a
few seconds, leaving the run directory at its last complete generation and no process
behind; it prints how to go on and exits 128 + the signal's number (130 for Ctrl-C)."""

from __future__ import annotations

import argparse
import logging
import signal
import sys
from collections.abc import Sequence
from pathlib import Path

from .. import (
    CreeptureError,
    Stopped,
    load_config,
    load_genome,
    restart_pinned_for,
    stop_on_signals,
)
from .parser import build_parser

STOP_WITHIN = 4.0  # s: a stop still unwinding by then is finished by force (promise: 5 s)


class Hint:
    """How to go on after a stop, as the running command knows it (it says so as it goes)."""

    def __init__(self) -> None:
        self.text = "nothing had started"

    def say(self, text: str) -> None:
        self.text = text

    def stop_line(self, signum: int) -> str:
        return f"stopped by {signal.Signals(signum).name}; {self.text}"


def work_numerics(args: argparse.Namespace) -> str:
    """The ``world.numerics`` of what this command will evaluate: the saved run's or
    genome's it continues or replays, else its config's (portable when unsure)."""
    if getattr(args, "numerics", None):
        return str(args.numerics)
    try:
        for name in ("resume", "genome", "run"):
            path = getattr(args, name, None)
            if not path or (name == "genome" and getattr(args, "config", None)):
                continue
            path = Path(path)
            if path.is_dir() and not (name == "genome" and (path / "best.yaml").exists()):
                return load_config(path / "config.yaml").world.numerics
            return load_genome(path / "best.yaml" if path.is_dir() else path
                               ).config.world.numerics
        return load_config(getattr(args, "config", None)).world.numerics
    except (CreeptureError, OSError, ValueError):
        return "portable"


def main(argv: Sequence[str] | None = None) -> int:
    logging.basicConfig(level=logging.WARNING, format="warning: %(message)s")
    args = build_parser().parse_args(argv)
    if argv is None:  # the command itself, not a call from Python: pin libm for its work
        restart_pinned_for(work_numerics(args))
    args.hint = hint = Hint()
    try:
        with stop_on_signals(deadline=STOP_WITHIN, last_words=hint.stop_line):
            return int(args.func(args))
    except Stopped as stop:
        print(f"\n{hint.stop_line(stop.signum)}", file=sys.stderr)
        return stop.exit_code
    except CreeptureError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("\ninterrupted; the run directory holds the last complete generation",
              file=sys.stderr)
        return 130
    except OSError as exc:
        where = f" {exc.filename}" if getattr(exc, "filename", None) else ""
        print(f"error: {exc.strerror or exc}{where}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())
