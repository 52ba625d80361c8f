"""A run directory on disk: its files, its single writer, and writes that a crash or a full
disk cannot tear.

    config.yaml       the config in force (rewritten atomically when it changes)
    history.csv       one row per generation, appended
    generations.bin   one record per generation, appended: that generation's best genome,
                      every member's fitness and lineage (``ga.Lineage``)
    steering.jsonl    the favourites chosen by hand, one line per generation they applied to
    best.yaml         the best genome so far (rewritten atomically)
    checkpoint.npz    everything needed to continue, including how long history.csv and
                      generations.bin were when it was written: the source of truth
    .lock             held (flock) by the one process writing the directory

Each generation is committed as a group: the appends, then best.yaml and checkpoint.npz
written to temporary files and renamed into place, the checkpoint last. If any write fails
(a full disk, a read-only mount), the appends are cut back and the temporary files removed:
the directory holds the previous generation, whole. Resuming cuts the appended files back to
the lengths the checkpoint recorded, so a crash between the appends and the checkpoint
leaves nothing behind either.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import io
import json
import os
import struct
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import RunError, RunLockedError

RECORD_MAGIC = b"CLGR"
_HEADER = struct.Struct("<4sQ")  # magic, length of the npz that follows


def _oserror(action: str, path: Path, exc: OSError) -> RunError:
    reason = exc.strerror or str(exc)
    if exc.errno in (errno.ENOSPC, errno.EDQUOT):
        reason = "no space left on the device"
    elif exc.errno == errno.EROFS:
        reason = "the file system is read-only"
    return RunError(f"cannot {action} {path}: {reason}")


class RunLock:
    """An exclusive flock on ``DIR/.lock``; the kernel releases it when its holder dies."""

    def __init__(self, directory: Path) -> None:
        self.path = directory / ".lock"
        self._fd: int | None = None

    def acquire(self) -> None:
        try:
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        except OSError as exc:
            raise _oserror("lock", self.path, exc) from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = os.read(fd, 4096).decode("utf-8", "replace").strip() or "another process"
            os.close(fd)
            raise RunLockedError(f"{self.path.parent} is being written by {holder}: wait for "
                                 "it to stop, or use another directory") from None
        os.ftruncate(fd, 0)
        command = " ".join(Path(a).name if i == 0 else a for i, a in enumerate(sys.argv))
        os.write(fd, f"process {os.getpid()} ({command})\n".encode())
        self._fd = fd

    def release(self) -> None:
        if self._fd is not None:
            os.close(self._fd)  # closing drops the flock
            self._fd = None

    @staticmethod
    def held_by_other(directory: Path) -> bool:
        """Whether another process holds ``directory``'s lock right now."""
        path = directory / ".lock"
        try:
            fd = os.open(path, os.O_RDONLY)
        except OSError:
            return False
        try:
            fcntl.flock(fd, fcntl.LOCK_SH | fcntl.LOCK_NB)
            return False
        except BlockingIOError:
            return True
        finally:
            os.close(fd)


def write_group(files: list[tuple[Path, bytes]]) -> None:
    """Write every file to a temporary name and fsync it, then rename each into place in
    order: either all are replaced, or (on any failure before the renames) none."""
    temps: list[tuple[str, Path]] = []
    try:
        for path, data in files:
            name = str(path.parent / f".{path.name}.{os.getpid()}.tmp")
            temps.append((name, path))
            with open(name, "wb") as f:
                f.write(data)
                f.flush()
                os.fsync(f.fileno())
    except OSError as exc:
        for name, _ in temps:
            with contextlib.suppress(OSError):
                os.unlink(name)
        raise _oserror("write", files[len(temps) - 1][0], exc) from None
    for name, path in temps:
        os.replace(name, path)
    _fsync_directory(files[0][0].parent)


def _fsync_directory(directory: Path) -> None:
    with contextlib.suppress(OSError):
        fd = os.open(directory, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)


class AppendFile:
    """A file that only grows, one fsynced append at a time; ``cut`` shrinks it back."""

    def __init__(self, path: Path) -> None:
        self.path = path

    def size(self) -> int:
        try:
            return self.path.stat().st_size
        except FileNotFoundError:
            return 0

    def append(self, data: bytes) -> None:
        before = self.size()
        try:
            with open(self.path, "ab") as f:
                f.write(data)
                f.flush()
                os.fsync(f.fileno())
        except OSError as exc:
            self.cut(before)
            raise _oserror("write", self.path, exc) from None

    def cut(self, size: int) -> None:
        """Shrink back to ``size`` bytes (possible even on a full disk)."""
        with contextlib.suppress(FileNotFoundError):
            if self.path.stat().st_size > size:
                os.truncate(self.path, size)


def pack_record(arrays: dict[str, np.ndarray]) -> bytes:
    buf = io.BytesIO()
    np.savez(buf, **arrays)  # type: ignore[arg-type]
    body = buf.getvalue()
    return _HEADER.pack(RECORD_MAGIC, len(body)) + body


def read_records(path: Path, limit: int | None = None) -> Iterator[dict[str, np.ndarray]]:
    """The records of a generations.bin, in order, up to byte ``limit``; a torn last
    record (a crash mid-append) is ignored."""
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        return
    end = len(data) if limit is None else min(limit, len(data))
    at = 0
    while at + _HEADER.size <= end:
        magic, length = _HEADER.unpack_from(data, at)
        if magic != RECORD_MAGIC or at + _HEADER.size + length > end:
            return
        with np.load(io.BytesIO(data[at + _HEADER.size:at + _HEADER.size + length]),
                     allow_pickle=False) as npz:
            yield {k: npz[k] for k in npz.files}
        at += _HEADER.size + length


def read_steering(path: Path) -> dict[int, list[int]]:
    """Favourites by the generation they were carried into."""
    out: dict[int, list[int]] = {}
    try:
        lines = path.read_text().splitlines()
    except FileNotFoundError:
        return out
    for line in lines:
        with contextlib.suppress(ValueError, KeyError, TypeError):
            item: Any = json.loads(line)
            out[int(item["generation"])] = [int(r) for r in item["favourites"]]
    return out
