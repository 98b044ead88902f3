"""`make bench-callgrind`: instructions per call, generated Rust against CasADi's C, counted by
`valgrind --tool=callgrind`. Unlike wall time this is repeatable on a noisy machine: each cell
is (count at 2000 calls − count at 0 calls) / 2000 for the same binary, inputs and pool.
Writes the callgrind record of docs/bench-casadi.md.
"""

from __future__ import annotations

import re
import subprocess
import sys
import tempfile
from pathlib import Path

from .bench_report import FUNCTIONS, arms, shipped, write_block
from .records import tool_version

DRIVER = Path("target/release/callgrind_driver")  # built by `make bench-callgrind`
CALLS = 2000


def count(args: list[str], out: Path) -> int:
    r = subprocess.run(
        ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", str(DRIVER), *args],
        capture_output=True,
        text=True,
        check=True,
    )
    return int(re.search(r"Collected : (\d+)", r.stderr).group(1))


def per_call(arm: str, f: str, side: str, tmp: Path) -> float:
    base = count([arm, f, side, "0"], tmp / "a.out")
    full = count([arm, f, side, str(CALLS)], tmp / "b.out")
    return (full - base) / CALLS


def main() -> int:
    if not DRIVER.exists():
        print("error: build it first: make bench-callgrind", file=sys.stderr)
        return 1
    rows = [
        "| arm | " + " | ".join(FUNCTIONS) + " | inverse_dynamics against `check/src/rnea.rs` (generated / RNEA) |",
        "|---|" + "---|" * (len(FUNCTIONS) + 1),
    ]
    ratios = []
    spatial = {name for name, model in shipped().items() if model == "spatial"}
    with tempfile.TemporaryDirectory() as d:
        for arm in arms():
            cells = []
            rust = {}
            for f in FUNCTIONS:
                rust[f], c = per_call(arm, f, "rust", Path(d)), per_call(arm, f, "casadi_c", Path(d))
                ratios.append((arm, f, rust[f] / c))
                cells.append(f"{rust[f]:.0f} / {c:.0f} = **{rust[f] / c:.2f}**")
            if arm in spatial:  # check/src/rnea.rs is planar
                cells.append("–")
            else:
                r, n = rust["inverse_dynamics"], per_call(arm, "-", "rnea", Path(d))
                cells.append(f"{r:.0f} / {n:.0f} = **{r / n:.2f}**")
            rows.append(f"| {arm} | " + " | ".join(cells) + " |")
            print(rows[-1], flush=True)
    intro = (
        f"Instructions per call (Rust / C = **ratio**), `valgrind --tool=callgrind`, "
        f"{tool_version(['valgrind', '--version'])}; "
        "same builds as the timing table (generic x86-64, no AVX)."
    )
    write_block("callgrind", "make bench-callgrind", intro, rows, ratios)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
