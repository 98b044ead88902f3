"""`make realtime`: the real-time evidence of every arm's control update, into docs/realtime.md.

For each arm of the C ABI and each controller law, with `ffi/tests/realtime.c`:

- instructions: `valgrind --tool=callgrind` counts one `hinfgen_<arm>_controller_update` per
  state, over 1000 seeded states spread over the joint ranges (and 1 in 8 with angles beyond the
  generated sine's fast path, |q| in [8e5, 8e6] rad), less the client requests' own cost;
- stack: the deepest byte the same updates overwrite on a painted thread stack;
- code: the machine code the update can execute, the closure of its direct calls in
  `libhinfgen_ffi.so` (objdump), and that no function of it is a panic path and no call in it
  is indirect.

The figures depend on the machine and the compiler: they are recorded in docs/realtime.md (every
arm) and docs/realtime.json (the data), and the real-time section of each design report quotes its
arm's figures for as long as its model hash is the one measured (design/realtime.py).
"""

from __future__ import annotations

import argparse
import json
import re
import subprocess
import tempfile
from pathlib import Path
from typing import Any

from design import f32_error, jsonrecord, measured, realtime
from tools import records

ROOT = Path(__file__).resolve().parents[1]
RECORD = ROOT / "docs" / "realtime.md"
JSON = realtime.RECORD
IR = ROOT / "design" / "ir"
LIB = ROOT / "target" / "release" / "libhinfgen_ffi.so"
HEADER = ROOT / "ffi" / "include" / "hinfgen.h"
STATES = 1000
# Names that mark a panic path in Rust's standard library.
PANIC = re.compile(r"panic|unwrap_failed|expect_failed|slice_index_|index_out_of_bounds|begin_unwind")
# The abort rustc places on every `extern "C"` function's unwind edge: reached only if a callee
# unwinds (and none of the update's callees can panic), it aborts instead of unwinding into C.
ABORT_GUARD = "core::panicking::panic_cannot_unwind"


def arms() -> list[str]:
    m = re.search(r"#define HINFGEN_FOR_EACH_ARM\(X\)(.*)", HEADER.read_text(encoding="utf-8"))
    assert m, "hinfgen.h has no HINFGEN_FOR_EACH_ARM"
    return re.findall(r"X\((\w+)\)", m.group(1))


def laws() -> list[tuple[str, int]]:
    found = re.findall(r"#define HINFGEN_LAW_(\w+) (\d+)", HEADER.read_text(encoding="utf-8"))
    return sorted(((name.lower(), int(v)) for name, v in found), key=lambda x: -x[1])


def instructions(binary: Path, arm: str, law: int) -> tuple[list[int], list[int]]:
    """Per-state instruction counts (in range, beyond the fast sine path)."""
    with tempfile.TemporaryDirectory() as d:
        out = Path(d) / "cg.out"
        subprocess.run(
            ["valgrind", "--tool=callgrind", "--collect-atstart=no", f"--callgrind-out-file={out}"]
            + [str(binary), "states", arm, str(law), str(STATES)],
            check=True,
            capture_output=True,
        )
        dumps = sorted(Path(d).glob("cg.out.*"), key=lambda p: int(p.suffix[1:]))
        counts: dict[str, list[int]] = {"baseline": [], "inrange": [], "beyond": []}
        for p in dumps:
            text = p.read_text(encoding="utf-8")
            trigger = re.search(r"Trigger: Client Request: (\w+)", text)
            total = re.search(r"^summary: (\d+)", text, flags=re.M)
            if trigger and total:
                counts[trigger.group(1)].append(int(total.group(1)))
    (base,) = counts["baseline"]
    assert len(counts["inrange"]) + len(counts["beyond"]) == STATES, (arm, law)
    return [c - base for c in counts["inrange"]], [c - base for c in counts["beyond"]]


def stack(binary: Path, arm: str, law: int) -> int:
    r = subprocess.run([str(binary), "stack", arm, str(law), str(STATES)], check=True, capture_output=True, text=True)
    m = re.search(r"stack_bytes: (\d+)", r.stdout)
    assert m, r.stdout
    return int(m.group(1))


class Code:
    """The functions of the shared library: sizes, and direct and indirect calls."""

    def __init__(self, lib: Path) -> None:
        self.size: dict[str, int] = {}
        at: dict[int, str] = {}
        nm = subprocess.run(
            ["nm", "-S", "--demangle", "--defined-only", str(lib)], check=True, capture_output=True, text=True
        ).stdout
        for line in nm.splitlines():
            parts = line.split(maxsplit=3)
            if len(parts) == 4 and parts[2] in "tTwW":
                self.size[parts[3]] = int(parts[1], 16)
                at[int(parts[0], 16)] = parts[3]
        # Calls through the GOT to the library's own functions: slot -> target (relative relocations).
        got: dict[int, str] = {}
        relocs = subprocess.run(["objdump", "-R", str(lib)], check=True, capture_output=True, text=True).stdout
        for m in re.finditer(r"^([0-9a-f]+) R_X86_64_RELATIVE\s+\*ABS\*\+0x([0-9a-f]+)$", relocs, flags=re.M):
            target = at.get(int(m.group(2), 16))
            if target:
                got[int(m.group(1), 16)] = target
        self.calls: dict[str, set[str]] = {}
        self.indirect: dict[str, int] = {}
        dis = subprocess.run(
            ["objdump", "-d", "--demangle", "--no-show-raw-insn", str(lib)], check=True, capture_output=True, text=True
        ).stdout
        current = ""
        for line in dis.splitlines():
            head = re.match(r"^[0-9a-f]+ <(.+)>:$", line)
            if head:
                current = head.group(1)
                self.calls.setdefault(current, set())
                self.indirect.setdefault(current, 0)
                continue
            call = re.search(r"\t(?:call|jmp)\s+[0-9a-f]+ <([^>+]+)>$", line)
            via_got = re.search(r"\t(?:call|jmp)\s+\*0x[0-9a-f]+\(%rip\)\s+# ([0-9a-f]+) ", line)
            if call and call.group(1) != current:
                self.calls[current].add(call.group(1))
            elif via_got and int(via_got.group(1), 16) in got:
                self.calls[current].add(got[int(via_got.group(1), 16)])
            elif re.search(r"\tcall\s+\*", line) or re.search(r"\tjmp\s+\*0x[0-9a-f]+\(%rip\)", line):
                # an indirect call or tail call (a `jmp *%reg` is a match's jump table, not a call)
                self.indirect[current] += 1

    def closure(self, root: str) -> set[str]:
        seen, todo = set(), [root]
        while todo:
            f = todo.pop()
            if f not in seen:
                seen.add(f)
                if f != ABORT_GUARD:
                    todo.extend(self.calls.get(f, ()))
        return seen


def text_size(lib: Path) -> int:
    out = subprocess.run(["size", "-A", str(lib)], check=True, capture_output=True, text=True).stdout
    m = re.search(r"^\.text\s+(\d+)", out, flags=re.M)
    return int(m.group(1)) if m else 0


def measure(binary: Path, arm: str, code: Code) -> dict[str, Any]:
    """One arm's record: its model hash, its update's code and, per law, instructions and stack."""
    update = f"hinfgen_{arm}_controller_update"
    reach = code.closure(update)
    guarded = ABORT_GUARD in reach
    reach.discard(ABORT_GUARD)
    panics = sorted(f for f in reach if PANIC.search(f))
    assert not panics, (arm, panics)
    doc = json.loads((IR / f"{arm}.json").read_text(encoding="utf-8"))
    out: dict[str, Any] = {
        "model_hash": doc["model_hash"],
        "code_bytes": sum(
            s for f, s in code.size.items() if f.startswith((f"hinfgen_{arm}_", f"hinfgen_generated_{arm}::"))
        ),
        "update": {
            "bytes": sum(code.size.get(f, 0) for f in reach),
            "functions": len(reach),
            "panics": panics,
            "indirect": sum(code.indirect.get(f, 0) for f in reach),
            "abort_guard": guarded,
        },
        "laws": {},
    }
    for name, value in laws():
        inrange, beyond = instructions(binary, arm, value)
        out["laws"][name] = {
            "in_range": [min(inrange), max(inrange)],
            "beyond": [min(beyond), max(beyond)],
            "max": max(inrange + beyond),
            "stack": stack(binary, arm, value),
        }
        print(f"{arm} {name}: {out['laws'][name]}", flush=True)
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--binary", type=Path, required=True)
    args = ap.parse_args()
    code = Code(LIB)
    record = {
        "stamp": records.stamp("make realtime"),
        "tools": f"`{records.tool_version(['valgrind', '--version'])}`, "
        f"`{records.tool_version(['rustc', '--version'])}`, release profile, generic x86-64 (no `fma`)",
        "states": STATES,
        "library_text": text_size(LIB),
        "arms": {arm: measure(args.binary, arm, code) for arm in arms()},
    }
    assert set(realtime.LAWS) == {name for name, _ in laws()}, laws()
    JSON.write_text(jsonrecord.dumps(record), encoding="utf-8")
    body = "\n".join(
        [
            f"{record['tools']}.",
            "",
            "Each row is one arm's `hinfgen_<arm>_controller_update` (the law, then saturation at the "
            "effort limits) from `ffi/tests/realtime.c`: instructions counted by callgrind per call over "
            f"{STATES} seeded states spread over the joint ranges, one in eight with |q| in [8e5, 8e6] rad "
            "(beyond `math::sincos`'s fast path, where it calls libm), less the client requests' own cost; "
            "the deepest stack byte those updates overwrite on a painted thread stack (so the figure "
            "includes the update's own frame); the bytes of machine code the update can execute, the "
            "closure of its direct calls in `libhinfgen_ffi.so`; and how many of those functions are "
            "panic paths of the standard library and how many calls are indirect (calls through the GOT "
            "to the library's own functions are followed). \"abort guard\": the update's unwind edge ends "
            'in `core::panicking::panic_cannot_unwind`, which rustc puts on every `extern "C"` function '
            "so that an unwinding callee aborts instead of crossing into C; no callee can start one.",
            "",
            *realtime.measured_rows(list(record["arms"].items()), with_arm=True),
            "",
            f"Library: `libhinfgen_ffi.so` .text {record['library_text']} bytes for every arm; "
            'code per arm (its `extern "C"` functions and the generated functions they call): '
            + ", ".join(f"`{arm}` {m['code_bytes']}" for arm, m in record["arms"].items())
            + " bytes. The same figures, per arm, end each design report (`design/ir/<arm>.report.md`); "
            "`docs/realtime.json` holds them as data.",
        ]
    )
    records.write(RECORD, "realtime", "make realtime", body)
    changed = measured.refresh(IR, record, f32_error.load_record())
    print(
        f"make realtime: {RECORD.relative_to(ROOT)}, {JSON.relative_to(ROOT)}; the real-time section of "
        f"{len(changed)} design reports ({', '.join(changed) or 'none changed'})"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
