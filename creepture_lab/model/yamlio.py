"""Safe YAML in and out: one loader for every file and upload the program reads.

Limits are enforced while parsing, before any large structure is built: a size cap, a nesting
cap and no aliases (the "billion laughs" expansion needs them, and no file of ours uses them).
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from pathlib import Path
from typing import Any

import yaml

from ..errors import ConfigError

MAX_BYTES = 4 * 1024 * 1024
MAX_DEPTH = 16


class _LimitedLoader(yaml.SafeLoader):
    """SafeLoader that refuses aliases and documents nested deeper than MAX_DEPTH."""

    def __init__(self, stream: str, error_cls: type[Exception]) -> None:
        super().__init__(stream)
        self._depth = 0
        self._error_cls = error_cls

    def compose_node(self, parent: Any, index: Any) -> Any:
        if self.check_event(yaml.AliasEvent):
            raise self._error_cls("YAML aliases (*name) are not allowed")
        self._depth += 1
        try:
            if self._depth > MAX_DEPTH:
                raise self._error_cls(f"YAML nested deeper than {MAX_DEPTH} levels")
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1


_CLoader = getattr(yaml, "CSafeLoader", None)  # libyaml's, when PyYAML was built with it
_REFER = object()  # _fast_load: the pure-Python loader decides


def _fast_load(data: str) -> Any:
    """The document through libyaml's C parser, when it is installed and the document is
    within the limits and well formed; else ``_REFER``, and the pure-Python loader (the same
    values, five times slower on genome files) reads it and says what is wrong."""
    if _CLoader is None or yaml.reader.Reader.NON_PRINTABLE.search(data):
        return _REFER
    try:
        depth = 0
        for event in yaml.parse(data, Loader=_CLoader):
            if isinstance(event, yaml.AliasEvent):
                return _REFER
            if isinstance(event, (yaml.MappingStartEvent, yaml.SequenceStartEvent)):
                depth += 1
                if depth > MAX_DEPTH:
                    return _REFER
            elif isinstance(event, (yaml.MappingEndEvent, yaml.SequenceEndEvent)):
                depth -= 1
        return yaml.load(data, Loader=_CLoader)
    except yaml.YAMLError:
        return _REFER


def load_yaml(
    data: str | bytes, what: str = "YAML", error_cls: type[Exception] = ConfigError
) -> Any:
    """Parse one YAML document safely; any problem raises ``error_cls`` with a one-line message."""
    if len(data) > MAX_BYTES:
        raise error_cls(f"{what} is larger than {MAX_BYTES // (1024 * 1024)} MiB")
    if isinstance(data, bytes):
        try:
            data = data.decode("utf-8")
        except UnicodeDecodeError:
            raise error_cls(f"{what} is not UTF-8 text") from None
    if "\x00" in data:
        raise error_cls(f"{what} is not text (contains NUL bytes)")
    fast = _fast_load(data)
    if fast is not _REFER:
        return fast
    loader = None
    try:
        loader = _LimitedLoader(data, error_cls)  # its reader already checks the characters
        return loader.get_single_data()
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or getattr(exc, "reason", None) or \
            str(exc).splitlines()[0]
        raise error_cls(f"{what} is not valid YAML{where}: {problem}") from None
    except RecursionError:
        raise error_cls(f"{what} is nested too deeply") from None
    finally:
        if loader is not None:
            loader.dispose()


def dump_yaml(data: Any) -> str:
    """Block-style YAML with keys in the order given; floats keep full precision (repr)."""
    return yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=120)


def read_text(path: str | os.PathLike[str], what: str, error_cls: type[Exception],
              limit: int = MAX_BYTES) -> bytes:
    """Read a user-named file, capped in size (``limit`` bytes), turning OS errors into
    one-line errors."""
    p = Path(path)
    try:
        if p.stat().st_size > limit:
            raise error_cls(f"{what} {p} is larger than {limit // (1024 * 1024)} MiB")
        return p.read_bytes()
    except OSError as exc:
        raise error_cls(f"cannot read {what} {p}: {exc.strerror or exc}") from None


def write_atomic(path: str | os.PathLike[str], text: str | bytes) -> None:
    """Write a file so that readers see either the old or the new content, never a torn one."""
    p = Path(path)
    data = text.encode("utf-8") if isinstance(text, str) else text
    fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".tmp", dir=p.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, p)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise
