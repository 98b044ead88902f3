"""A measured section of an arm's design report: what one control update costs a real-time loop.

It has two parts:

- what the IR says, deterministic like the rest of the report: the operations of each law's
  straight-line code after CSE, counted per kind;
- what `make realtime` measured (tools/realtime.py, recorded in `docs/realtime.json` with the
  machine, the date and the tools): instructions per update over 1000 states, the stack it
  uses, its code, and its panic paths and indirect calls.

The measurement belongs to compiled code, so the section quotes it only when the record was made
from this arm's `model_hash` (what compiled code depends on; a gain change leaves it alone).
Otherwise it says that this model's update is not measured, never a figure of other code.
`make realtime` rewrites the section of every arm's report in place (`measured.refresh`) with the
same function `python -m design build` renders it with, so `make check` holds both to the same
bytes.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from . import jsonrecord

RECORD = Path(__file__).resolve().parents[1] / "docs" / "realtime.json"
HEADING = "## Real-time: the control update"
LAWS = ("hinf_torque", "computed_torque")
# The generated sine's fast path (`math::sincos`): beyond it the update calls libm.
FAST_SINE = "8·10⁵ rad"


def load_record(path: Path = RECORD) -> dict[str, Any] | None:
    """The record `make realtime` wrote, or None if there is none."""
    return jsonrecord.load(path)


def measured_rows(measured: list[tuple[str, dict[str, Any]]], with_arm: bool) -> list[str]:
    """The table of measured updates: one row per (arm, law), the arm's column only if `with_arm`."""
    arm_col = "| arm " if with_arm else ""
    rows = [
        f"{arm_col}| law | instructions over the joint ranges: min–max (spread) | beyond the fast sine path: "
        "min–max | max of all states | stack [bytes] | update code [bytes] (functions) | panic paths, indirect calls |",
        "|---" * (8 if with_arm else 7) + "|",
    ]
    for arm, m in measured:
        u = m["update"]
        calls = f"{', '.join(u['panics']) or 'none'}, {u['indirect'] or 'none'}"
        calls += " (abort guard)" if u["abort_guard"] else ""
        for law in LAWS:
            x = m["laws"][law]
            lo, hi = x["in_range"]
            spread = (hi - lo) / hi
            rows.append(
                (f"| {arm} " if with_arm else "")
                + f"| {law} | {lo}–{hi} ({spread:.2%}) | {x['beyond'][0]}–{x['beyond'][1]} | **{x['max']}** "
                f"| {x['stack']} | {u['bytes']} ({u['functions']}) | {calls} |"
            )
    return rows


def section(doc: dict[str, Any], record: dict[str, Any] | None) -> str:
    """The report's real-time section for the IR `doc`, quoting `record` if it measured this model."""
    name, n = doc["arm"]["name"], doc["arm"]["n"]
    functions = {f["name"]: f for f in doc["functions"]}
    lines = [
        HEADING,
        "",
        f"The C ABI's `hinfgen_{name}_controller_update` (`ffi/`; the C++ wrapper's `update()` calls it) runs one "
        "law on (q, q̇, q_ref, q̇_ref, q̈_ref) and saturates the torque at the effort limits. The generated code is "
        "straight-line: no loop and no allocation (the crates are `no_std` without `alloc`); its only branches on "
        f"data are the choice of law, the {n} saturations, and the sine's fallback to libm for |q| ≥ {FAST_SINE}.",
        "",
        "| law | operations after CSE, by kind |",
        "|---|---|",
    ]
    for law in LAWS:
        f = functions[law]
        kinds = ", ".join(f"{k} {v}" for k, v in sorted(f["op_counts"].items()))
        lines.append(f"| {law} | {f['op_count']} ({kinds}) |")
    lines.append("")
    measured = (record or {}).get("arms", {}).get(name)
    if record is None or measured is None or measured["model_hash"] != doc["model_hash"]:
        lines += [
            f"This model's update (model hash `{doc['model_hash'][:16]}`) is not measured yet: `make realtime` "
            "counts its instructions (callgrind), paints its stack and reads its code, and writes the figures here "
            "and in `docs/realtime.md`.",
            "",
        ]
        return "\n".join(lines)
    lines += [
        f"{record['stamp']} For this model (model hash `{doc['model_hash'][:16]}`): {record['tools']}.",
        "",
        f"Per update, over {record['states']} seeded states spread over the joint ranges, one in eight with |q| in "
        f"[8e5, 8e6] rad (beyond the fast sine path): instructions counted by callgrind; the deepest byte of a "
        "painted thread stack the updates overwrite; and the machine code the update can execute (the closure of "
        "its direct calls in `libhinfgen_ffi.so`), with how many of those functions are panic paths of the "
        'standard library and how many calls are indirect. The abort guard is the `extern "C"` function\'s '
        "unwind edge, which rustc ends in an abort; no callee can start an unwind.",
        "",
        *measured_rows([(name, measured)], with_arm=False),
        "",
        f"Library: `libhinfgen_ffi.so` has {record['library_text']} bytes of `.text` for every arm of the build; "
        f'this arm\'s `extern "C"` functions and the generated code they call take {measured["code_bytes"]} bytes. '
        "`make test` runs 10⁶ updates of every arm under a counting `malloc` and `operator new` "
        "(`ffi/tests/no_alloc.cpp`): none allocates.",
        "",
    ]
    return "\n".join(lines)
