"""The measured sections that end every design report, in a fixed order: the real-time section
(realtime.py), then the single-precision one (f32_error.py).

Each quotes a record under docs/ that a make verb writes (`make realtime`, `make f32-error`), for
as long as the record was made from the arm's `model_hash`. `python -m design build` renders them
with `tail`, and each verb rewrites them in place with `refresh`, so `make check` holds both to
the same bytes.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from . import commit, f32_error, realtime

# The first heading of the tail: everything from it to the end of a report is `tail`'s.
HEADING = realtime.HEADING


def tail(doc: dict[str, Any], realtime_record: dict[str, Any] | None, f32_record: dict[str, Any] | None) -> str:
    """The measured sections of the report of the IR `doc`, quoting the records that measured this model."""
    return realtime.section(doc, realtime_record) + "\n" + f32_error.section(doc, f32_record)


def current(doc: dict[str, Any]) -> str:
    """`tail` with the records as docs/ holds them."""
    return tail(doc, realtime.load_record(), f32_error.load_record())


def refresh(out: Path, realtime_record: dict[str, Any] | None, f32_record: dict[str, Any] | None) -> list[str]:
    """Rewrite the measured sections of every design report in `out` for the records, with each
    arm's stamp, as one set (commit.py); the arms whose report changed."""
    files: dict[str, str] = {}
    changed = []
    for path in sorted(out.glob("*.json")):
        if path.name.endswith(".reference.json"):
            continue
        name = path.stem
        own = {f"{name}.json": path.read_text(encoding="utf-8")}
        for suffix in (".reference.json", ".report.md"):
            if (out / f"{name}{suffix}").is_file():
                own[f"{name}{suffix}"] = (out / f"{name}{suffix}").read_text(encoding="utf-8")
        report = own.get(f"{name}.report.md")
        if report is None or HEADING not in report:
            continue
        new = report[: report.index(HEADING)] + tail(json.loads(own[f"{name}.json"]), realtime_record, f32_record)
        if new != report:
            own[f"{name}.report.md"] = new
            files[f"{name}.report.md"] = new
            files[f"{name}.sha256"] = commit.stamp(own)
            changed.append(name)
    if files:
        commit.commit(out, files)
    return changed
