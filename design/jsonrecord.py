"""The JSON records in docs/ that the design reports quote (`docs/realtime.json`,
`docs/f32-error.json`): read, or None where none was written, and written in one stable format
(sorted keys, so the same measurement gives the same bytes)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any


def load(path: Path) -> dict[str, Any] | None:
    """The record at `path`, or None if there is none."""
    try:
        record: dict[str, Any] = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        return None
    return record


def dumps(record: dict[str, Any]) -> str:
    """A record as its file holds it."""
    return json.dumps(record, sort_keys=True, indent=1, ensure_ascii=False) + "\n"
