"""The resumable tables of docs/results' scripts: each finished row is one JSON line in a
file, printed as it is written, so an interrupted script redoes only what is missing."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any


class RowLog:
    """The rows of ``file`` so far, and the next ones appended to it as they finish."""

    def __init__(self, file: Path) -> None:
        self.file = file
        self.rows: list[dict[str, Any]] = (
            [json.loads(line) for line in file.read_text().splitlines()]
            if file.exists() else [])

    def has(self, **fields: Any) -> bool:
        """Whether a row with these values is already done."""
        return any(all(row.get(k) == v for k, v in fields.items()) for row in self.rows)

    def add(self, row: dict[str, Any]) -> None:
        print(json.dumps(row), flush=True)
        with self.file.open("a") as f:
            f.write(json.dumps(row) + "\n")
        self.rows.append(row)
