"""`make bench-report`: criterion's medians -> a Markdown table in docs/bench-casadi.md.

Reads target/criterion/<arm>.<function>/{rust,casadi_c}/new/estimates.json (one `make bench`
run, so the ratios compare measurements taken minutes apart on the same machine) and replaces
the file's bench-report record.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from design.functions import BENCHMARKED as FUNCTIONS

from . import records
from .records import DOCS

# Every shipped arm (design/ir), then every benchmark arm `make bench-generate` wrote (by number
# of links).
BENCH_ARMS = Path("target/bench/arms")
SHIPPED_IR = Path("design/ir")


def shipped() -> dict[str, str]:
    """Each shipped arm's name -> its model ("planar" or "spatial"), from its IR."""
    out = {}
    for p in sorted(SHIPPED_IR.glob("*.json")):
        if not p.name.endswith(".reference.json"):
            out[p.stem] = json.loads(p.read_text(encoding="utf-8"))["arm"]["model"]
    return out


def arms() -> list[str]:
    bench = sorted((p.stem for p in BENCH_ARMS.glob("*.toml")), key=lambda name: (len(name), name))
    return [*shipped(), *bench]


RECORD = DOCS / "bench-casadi.md"


def median_ns(root: Path, group: str, side: str) -> float | None:
    path = root / group / side / "new" / "estimates.json"
    if not path.exists():
        return None
    return json.loads(path.read_text())["median"]["point_estimate"]


def table(root: Path) -> tuple[str, list[tuple[str, str, float]]]:
    rows, ratios = [], []
    head = "| arm | " + " | ".join(FUNCTIONS) + " |"
    rows.append(head[:-1] + "| inverse_dynamics, recursive Newton–Euler [ns] (symbolic / RNEA) |")
    rows.append("|---|" + "---|" * (len(FUNCTIONS) + 1))
    for arm in arms():
        cells = []
        for f in FUNCTIONS:
            r, c = median_ns(root, f"{arm}.{f}", "rust"), median_ns(root, f"{arm}.{f}", "casadi_c")
            if r is None or c is None:
                cells.append("–")
                continue
            ratios.append((arm, f, r / c))
            cells.append(f"{r:.1f} / {c:.1f} = **{r / c:.2f}**")
        rnea = median_ns(root, f"{arm}.inverse_dynamics_rnea", "rust")
        sym = median_ns(root, f"{arm}.inverse_dynamics", "rust")
        cells.append("–" if rnea is None or sym is None else f"{rnea:.1f} ({sym / rnea:.2f})")
        rows.append(f"| {arm} | " + " | ".join(cells) + " |")
    return "\n".join(rows), ratios


def write_block(name: str, verb: str, intro: str, table: list[str], ratios: list[tuple[str, str, float]]) -> None:
    """The record `name` of docs/bench-casadi.md: intro, table, and the worst ratio; also printed."""
    worst = max(ratios, key=lambda x: x[2])
    above = [f"{a}.{f} ({r:.2f})" for a, f, r in ratios if r > 1.0]
    verdict = f"Worst ratio: {worst[0]}.{worst[1]} at {worst[2]:.2f}. " + (
        "Every ratio is at most 1.0." if not above else "Above 1.0: " + ", ".join(above) + "."
    )
    print(records.write(RECORD, name, verb, "\n".join([intro, "", *table, "", verdict])))


def main() -> int:
    root = Path("target/criterion")
    body, ratios = table(root)
    if not ratios:
        print("no criterion results under target/criterion: run `make bench` first", file=sys.stderr)
        return 1
    intro = (
        f"{records.tool_version(['rustc', '--version'])}, "
        f"{records.tool_version(['cc', '--version'])}. Rust: `--release` (opt-level 3), no target-cpu; C: `cc -O3` "
        "through the `cc` crate, no -march; both generic x86-64. Cells: Rust ns / C ns per call = **Rust/C**, "
        "criterion medians from one `make bench` run, inputs cycled through 1024 seeded states."
    )
    write_block("bench-report", "make bench-report", intro, [body], ratios)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
