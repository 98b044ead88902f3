"""`make embedded`: run the Cortex-M4F firmware under QEMU and record its figures into docs/embedded.md.

The firmware (embedded/) prints one RESULT line per arm, function and precision (its worst error
at the reference states against its bound), one TIMING line (instructions per call, counted by
SysTick under `-icount shift=0`, and the stack it used), and SINCOS lines; it exits 0 when every
error is within its bound. This adds, from the ELF (arm-none-eabi-nm and -objdump), the `.text`
bytes of each function with everything it calls, and an estimate of its cycles at 168 MHz.
"""

from __future__ import annotations

import argparse
import re
import subprocess
from pathlib import Path

from tools import records

ROOT = Path(__file__).resolve().parents[1]
RECORD = ROOT / "docs" / "embedded.md"
README = ROOT / "README.md"
QEMU = [
    "qemu-system-arm", "-cpu", "cortex-m4", "-machine", "mps2-an386", "-nographic",
    "-semihosting-config", "enable=on,target=native", "-icount", "shift=0", "-kernel",
]  # fmt: skip
CLOCK_HZ = 168e6
# Cortex-M4 Technical Reference Manual, 3.3 (instruction timings) and the FPU's 7.2: VDIV.F32
# and VSQRT.F32 take 14 cycles, the other FPU and ALU operations 1, a taken branch 1 plus a
# pipeline refill of 1 to 3 (here 2, for each call and each return).
EXTRA_CYCLES = {"vdiv.f32": 13, "vsqrt.f32": 13}
CALL_CYCLES = 2


def fields(line: str) -> dict[str, str]:
    return dict(kv.split("=", 1) for kv in line.split()[1:])


def functions(elf: Path) -> dict[str, tuple[int, list[str]]]:
    """Every function of the ELF: its size in bytes and the functions it branches to."""
    dump = subprocess.run(
        ["arm-none-eabi-objdump", "-d", "--no-show-raw-insn", str(elf)], capture_output=True, text=True, check=True
    ).stdout
    out: dict[str, tuple[int, list[str]]] = {}
    name, insns = "", []  # type: ignore[var-annotated]
    for line in dump.splitlines():
        m = re.match(r"^[0-9a-f]+ <(.+)>:$", line)
        if m:
            if name:
                out[name] = (0, insns)
            name, insns = m.group(1), []
        elif name and "\t" in line:
            insns.append(line.split("\t", 1)[1].strip())
    if name:
        out[name] = (0, insns)
    sizes = subprocess.run(["arm-none-eabi-nm", "-S", str(elf)], capture_output=True, text=True, check=True).stdout
    for line in sizes.splitlines():
        parts = line.split()
        if len(parts) == 4 and parts[3] in out:
            out[parts[3]] = (int(parts[1], 16), out[parts[3]][1])
    return out


def closure(funcs: dict[str, tuple[int, list[str]]], root: str) -> list[str]:
    """`root` and every function it calls, directly or not."""
    seen, todo = [root], [root]
    while todo:
        for insn in funcs[todo.pop()][1]:
            m = re.match(r"^(bl|b\.w|b)\s+[0-9a-f]+ <([^+>]+)>", insn)
            if m and m.group(2) in funcs and m.group(2) not in seen:
                seen.append(m.group(2))
                todo.append(m.group(2))
    return seen


def symbol(funcs: dict[str, tuple[int, list[str]]], crate: str, path: str) -> str:
    """The mangled name of `crate::path`: in both the legacy (`_ZN`) and the v0 (`_R`) Rust
    mangling a path's identifiers stand length-prefixed and in a row."""
    parts = [crate, *path.split("::")]
    key = "".join(f"{len(p)}{p}" for p in parts)
    found = [s for s in funcs if key in s and s.startswith(("_ZN", "_R"))]
    if len(found) != 1:
        raise SystemExit(
            f"error: {crate}::{path}: {len(found)} symbols in the firmware (is it built with debug symbols?)"
        )
    return found[0]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--elf", type=Path, required=True)
    ap.add_argument("--toolchain", default="", help="the compiler that built the firmware, for the record")
    args = ap.parse_args()
    r = subprocess.run([*QEMU, str(args.elf)], capture_output=True, text=True, timeout=600)
    print(r.stdout, end="")
    lines = r.stdout.splitlines()
    if r.returncode != 0 or not any(line == "DONE ok=1" for line in lines):
        raise SystemExit(f"error: the firmware under QEMU exited with {r.returncode}: an error beyond its bound")
    funcs = functions(args.elf)
    results = {(f["arm"], f["function"], f["precision"]): f for f in map(fields, lines) if f and "worst" in f}
    rows = [
        "| arm | function | precision | worst error at the reference states | bound | `.text` with callees [B]"
        " | own `.text` [B] | stack [B] | instructions per call | cycles at 168 MHz (estimate)"
        " | µs at 168 MHz (estimate) |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    summary_rows = []
    for line in lines:
        if not line.startswith("TIMING "):
            continue
        t = fields(line)
        crate = f"hinfgen_generated_{t['arm']}"
        path = t["function"] if t["precision"] == "f64" else f"single::{t['function']}"
        called = closure(funcs, symbol(funcs, crate, path))
        text = sum(funcs[s][0] for s in called)
        body = [i.split()[0] for s in called[:1] for i in funcs[s][1] if i.split()]
        extra = sum(EXTRA_CYCLES.get(op, 0) for op in body)
        # each call in the body and its return; soft-float helpers' own branches are not counted
        calls = sum(1 for op in body if op == "bl")
        instructions = float(t["instructions"])
        cycles = instructions + extra + 2 * CALL_CYCLES * calls
        res = results[(t["arm"], t["function"], t["precision"])]
        rows.append(
            f"| {t['arm']} | `{t['function']}` | {t['precision']} | {float(res['worst']):.2e}"
            f" | {float(res['bound']):.1e} | {text} | {funcs[called[0]][0]} | {t['stack']}"
            f" | {instructions:.0f} | {cycles:.0f} | {cycles / CLOCK_HZ * 1e6:.1f} |"
        )
        if t["function"] == "hinf_torque":
            summary_rows.append(
                f"| {t['arm']} | `hinf_torque` | {t['precision']} | {instructions:.0f}"
                f" | {cycles / CLOCK_HZ * 1e6:.1f} | {text} | {t['stack']} |"
            )
    sincos = [fields(line) for line in lines if line.startswith("SINCOS ")]
    calib = next(fields(line) for line in lines if line.startswith("CALIBRATION "))
    body = "\n".join(
        [
            "The firmware of embedded/ under QEMU"
            " (`qemu-system-arm -machine mps2-an386 -cpu cortex-m4 -icount shift=0`),"
            f" built by {args.toolchain or 'the Debian toolchain'} for thumbv7em-none-eabihf"
            " (`-Zbuild-std=core`, opt-level 3, fat LTO): f64 is software floating point, f32 the FPU.",
            "Errors are ||y - CasADi||inf / (1 + ||CasADi||inf) at the arm's reference states; the f32 bound is",
            "the one `make f32-error` derives (docs/f32-error.md), the f64 tolerance 1e-10. Instructions are counted",
            f"by SysTick ({calib['instructions_per_tick']} instructions per tick,"
            " calibrated on a loop of known length),"
            " the mean of 16 calls at the first reference state with the arm's design. `.text` is the function's",
            "symbol and every function it calls (nm sizes, calls followed in the disassembly; in f32 that includes",
            "libm's `sincosf` and the f64 routines it calls, reached only for angles of 6000 rad or more), own `.text`",
            "the function alone. The cycle estimate",
            "counts every instruction as 1 cycle, 13 more per VDIV.F32 or VSQRT.F32 (14 cycles each on the Cortex-M4),"
            " and 2 per call and return; QEMU does not model cycles, so it is an estimate, not a measurement.",
            "",
            *rows,
            "",
            "One sin/cos pair of one angle, instructions per call: "
            + ", ".join(f"`{s['impl']}` {s['instructions']}" for s in sincos)
            + " (`single` is `math::single::sincos`; `libm` is libm's `sincosf`, which evaluates in f64).",
        ]
    )
    print(records.write(RECORD, "embedded", "make embedded", body))
    summary = [
        "| arm | controller update | precision | instructions | µs at 168 MHz (estimate) | `.text` [B] | stack [B] |",
        "|---|---|---|---|---|---|---|",
        *summary_rows,
    ]
    records.write(README, "embedded", "make embedded", "\n".join(summary))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
