"""Op counts and derive times: the shipped arms, and general arms with n = 2…8.

`make op-table` writes a Markdown table into docs/op-counts.md (and prints it). The general arms are seeded random
but physical (relative angles, uniform rods with 20 % mass and length spread); they are built
in memory and never written. Where design/ measured several derivations of a function and
shipped the cheapest, the cell shows the shipped count and every candidate's, e.g.
`176 (lagrangian 1074, recursive 176)`.
"""

from __future__ import annotations

import platform
import sys
import time
from pathlib import Path

import casadi as ca

from design import config, functions, ir
from design.functions import BENCHMARKED as COLUMNS

from . import records
from .arms import general_arm


def _cell(f: dict[str, object]) -> str:
    alternatives = f.get("alternatives")
    if not isinstance(alternatives, dict):
        return str(f["op_count"])
    return f"{f['op_count']} ({', '.join(f'{k} {v}' for k, v in sorted(alternatives.items()))})"


def row(cfg: config.ArmConfig) -> str:
    t0 = time.perf_counter()
    design = functions.build(cfg)
    fns = {s.function.name(): ir.function_ir(s) for s in design.functions}
    elapsed = time.perf_counter() - t0
    counts = " | ".join(_cell(fns[c]) for c in COLUMNS)
    return f"| {cfg.name} | {cfg.n} | {counts} | {elapsed:.2f} |"


def main() -> int:
    rows = [
        "| arm | n | " + " | ".join(COLUMNS) + " | derive + export [s] |",
        "|---|---|" + "---|" * len(COLUMNS) + "---|",
    ]
    for path in sorted(Path("design/arms").glob("*.toml")):
        rows.append(row(config.load(path)))
        print(rows[-1], flush=True)
    for n in range(2, 9):
        doc = general_arm(n)
        rows.append(row(config.parse(doc, f"{doc['name']}.toml")))
        print(rows[-1], flush=True)
    intro = (
        f"Python {platform.python_version()}, CasADi {ca.__version__}. Operations after CSE (inputs, outputs and "
        "constants not counted); the time is derivation plus IR export of every function of the arm."
    )
    records.write(records.DOCS / "op-counts.md", "op-table", "make op-table", "\n".join([intro, "", *rows]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
