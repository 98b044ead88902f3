"""The design report's section on single precision: the error of the arm's f32 functions.

Each arm crate's module `single` (cargo feature `f32`) is the arm's IR printed in f32, its
functions of several outputs aside (design/functions.py `DOUBLE_ONLY`). `make f32-error`
(tools/f32_error.py) evaluates every one of its functions and the f64 ones at 10⁵ seeded states
and records, per arm and function, the relative error ‖f32 − f64‖∞ / (1 + ‖f64‖∞) at p50, p99
and max, and the largest bound the running error analysis derives from the IR over those
states, in `docs/f32-error.json` with the machine and the date.

The measurement belongs to compiled code, so the section quotes it only when the record was made
from this arm's `model_hash`; otherwise it says that this model's f32 functions are not measured,
never a figure of other code. `make f32-error` rewrites the section of every arm's report in
place through `measured.refresh`, with the same function `python -m design build` renders it with.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from . import jsonrecord

RECORD = Path(__file__).resolve().parents[1] / "docs" / "f32-error.json"
HEADING = "## Single precision: the error of the f32 functions"


def load_record(path: Path = RECORD) -> dict[str, Any] | None:
    """The record `make f32-error` wrote, or None if there is none."""
    return jsonrecord.load(path)


def rows(functions: list[dict[str, Any]]) -> list[str]:
    """The table of one arm's measured functions: p50, p99, max and the largest derived bound."""
    out = [
        "| function | p50 | p99 | max | derived bound (max over the states) |",
        "|---|---|---|---|---|",
    ]
    for f in functions:
        out.append(f"| `{f['function']}` | {f['p50']:.2e} | {f['p99']:.2e} | {f['max']:.2e} | {f['bound']:.2e} |")
    return out


def section(doc: dict[str, Any], record: dict[str, Any] | None) -> str:
    """The report's single-precision section for the IR `doc`, quoting `record` if it measured this model."""
    name = doc["arm"]["name"]
    lines = [
        HEADING,
        "",
        "The arm crate's module `single` (cargo feature `f32`) is this IR printed in f32, for FPUs without "
        "double precision: every operation in f32, every constant rounded once from the IR's f64; the functions "
        "of several outputs (the closed-loop functions, their Jacobians, the fused derivatives) are f64 only. `make "
        "f32-error` evaluates each of its functions and the f64 one at seeded states (joint positions over the "
        "joint ranges, velocities, accelerations and torques within the arm's limits; gains and parameters from "
        "the arm's reference file) and asserts every output element under the bound a running error analysis "
        "derives from the IR at that state (u = 2⁻²⁴ per rounding; divisions by the pivots of M's solve carry "
        "cond(M)).",
        "",
    ]
    measured = (record or {}).get("arms", {}).get(name)
    if record is None or measured is None or measured["model_hash"] != doc["model_hash"]:
        lines += [
            f"This model's f32 functions (model hash `{doc['model_hash'][:16]}`) are not measured yet: `make "
            "f32-error` measures them against f64 and writes the figures here and in `docs/f32-error.md`.",
            "",
        ]
        return "\n".join(lines)
    lines += [
        f"{record['stamp']} For this model (model hash `{doc['model_hash'][:16]}`), over {record['states']} "
        "seeded states: the relative error ‖f32 − f64‖∞ / (1 + ‖f64‖∞) at p50, p99 and max, and the largest "
        "derived bound over the states in the same measure.",
        "",
        *rows(measured["functions"]),
        "",
    ]
    return "\n".join(lines)
