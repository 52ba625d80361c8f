"""Pinning libm for the processes the package starts (docs/numerics.md).

The engines' compiled code calls libm (chipmunk's cos, sin, pow; Box2D's sinf, cosf), and
glibc picks each function's variant by CPU when a process starts: the FMA one where the CPU
has FMA. Nothing can change that choice in a running process, so the ``creepture-lab``
command starts itself again, at once, with ``GLIBC_TUNABLES`` set
(``model.numerics.LIBM_PIN``) when its work uses portable numerics, and without it when its
work is a native file's (so files made before portable numerics replay as they did). Worker
processes and a local Dask cluster inherit the environment.

Only glibc on x86-64 has the switch. Elsewhere (macOS, Windows, musl, ARM) the engines use
the platform's libm as it is; the files record it and ``replay`` says so.
"""

from __future__ import annotations

import os
import platform
import sys
from collections.abc import Mapping

from ..model.numerics import LIBM_PIN, libm_pinned

MARK = "CREEPTURE_LAB_LIBM"  # set when this package changed GLIBC_TUNABLES


def can_pin() -> bool:
    return (platform.system() == "Linux" and platform.machine() in ("x86_64", "AMD64")
            and platform.libc_ver()[0] == "glibc")


def pinned_environ(environ: Mapping[str, str]) -> dict[str, str]:
    """``environ`` with LIBM_PIN added to GLIBC_TUNABLES."""
    env = dict(environ)
    entries = [e for e in env.get("GLIBC_TUNABLES", "").split(":") if e]
    if LIBM_PIN not in entries:
        env["GLIBC_TUNABLES"] = ":".join([*entries, LIBM_PIN])
        env[MARK] = "pinned"
    return env


def unpinned_environ(environ: Mapping[str, str]) -> dict[str, str]:
    """``environ`` without the pin this package added (one a user set stays)."""
    env = dict(environ)
    if env.pop(MARK, None) is None:
        return env
    entries = [e for e in env.get("GLIBC_TUNABLES", "").split(":") if e and e != LIBM_PIN]
    if entries:
        env["GLIBC_TUNABLES"] = ":".join(entries)
    else:
        env.pop("GLIBC_TUNABLES", None)
    return env


def restart_pinned_for(numerics: str) -> None:
    """Start this process again (same pid, same arguments) with libm pinned if ``numerics``
    is portable, unpinned if native and the pin was this package's; return if it already is.
    Call it before anything has started: threads, files, workers."""
    if not can_pin():
        return
    want = numerics == "portable"
    if want == libm_pinned():
        return
    env = pinned_environ(os.environ) if want else unpinned_environ(os.environ)
    if libm_pinned(env) == libm_pinned():
        return  # a user's own pin: leave it
    sys.stdout.flush()
    sys.stderr.flush()
    os.execve(sys.executable, sys.orig_argv, env)
