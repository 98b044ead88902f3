"""`make scaling`: how the symbolic pipeline's costs grow with the number of links.

For general arms with n = 2…8, 10 and 12 (seeded random uniform rods, relative angles) it
records the derivation time, the IR size, the op counts, the generated lines of code, the
release compile time of a crate holding just that arm, and ns per call of the generated
functions. Each arm's crate lives in a throwaway directory outside the repository with a small
timing harness (a loop over 1024 seeded states, median of 15 repeats: a measurement, not a
criterion benchmark; `make bench` has criterion's figures for n <= 8). It writes
`docs/scaling.md`, `docs/scaling.svg` and `docs/scaling.png`, and fits the growth exponents.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np
import tomli_w

from design import config, functions, ir

from . import records
from .arms import general_arm

NS = [2, 3, 4, 5, 6, 7, 8, 10, 12]
TIMED = ("mass_matrix", "inverse_dynamics", "forward_dynamics", "hinf_torque")
DERIVE_LIMIT_S = 60.0
# A planar recursive Newton–Euler pass costs about 45 flops and one sincos per link (our count:
# ~23 in the forward pass for the joint and centre-of-mass accelerations, ~20 backward for force
# and moment, 2 for the angle sums). An estimate to compare op counts with, not a measurement.
RNEA_FLOPS_PER_LINK = 45

# The harness is a plain Rust program, generic over the arm crate's `Arm` trait: it needs no
# filling in, only a crate called `arm` beside it.
HARNESS = Path(__file__).with_name("scaling_harness.rs")


def measure(n: int, work: Path, root: Path) -> dict[str, Any]:
    doc = general_arm(n)
    t0 = time.perf_counter()
    design = functions.build(config.parse(doc, f"{doc['name']}.toml"))
    ir_doc = ir.build_ir(design, source=f"general_arm({n})")
    derive_s = time.perf_counter() - t0
    text = ir.dumps(ir_doc)
    ir_dir = work / f"ir{n}"
    ir_dir.mkdir(parents=True)
    (ir_dir / f"{doc['name']}.json").write_text(text)
    crate = work / f"crate{n}"
    codegen = [str(root / "target/release/hinfgen-codegen"), "--ir", str(ir_dir), "--out", str(crate / "arm")]
    options = ["--crate-name", "arm", "--arm-dir", "scaling", "--standalone", "--regenerate", "make scaling"]
    subprocess.run([*codegen, *options], check=True, capture_output=True)
    arm_src = crate / "arm/arms" / doc["name"] / "src/lib.rs"
    loc = len(arm_src.read_text().splitlines())
    manifest = {
        "package": {"name": "harness", "version": "0.1.0", "edition": "2024", "publish": False},
        "dependencies": {"arm": {"path": "arm"}, "hinfgen-core": {"path": str(root / "core")}},
        "workspace": {},
    }
    (crate / "Cargo.toml").write_text(tomli_w.dumps(manifest))
    (crate / "src").mkdir()
    shutil.copy(HARNESS, crate / "src/main.rs")
    env_target = str(work / f"target{n}")
    subprocess.run(
        ["cargo", "build", "--release", "-p", "arm", "--target-dir", env_target],
        cwd=crate,
        check=True,
        capture_output=True,
    )  # dependencies first, so the timing below is the arm crate alone
    arm_src.touch()
    t0 = time.perf_counter()
    subprocess.run(
        ["cargo", "build", "--release", "-p", f"arm-{doc['name']}", "--target-dir", env_target],
        cwd=crate,
        check=True,
        capture_output=True,
    )
    compile_s = time.perf_counter() - t0
    out = subprocess.run(
        ["cargo", "run", "--release", "--target-dir", env_target], cwd=crate, check=True, capture_output=True, text=True
    ).stdout
    ns = {line.split()[0]: float(line.split()[1]) for line in out.splitlines()}
    ops = {f["name"]: f["op_count"] for f in ir_doc["functions"]}
    return {
        "n": n,
        "derive_s": derive_s,
        "ir_bytes": len(text.encode()),
        "loc": loc,
        "compile_s": compile_s,
        "ops": ops,
        "ns": ns,
    }


def fit(ns: list[int], ys: list[float]) -> float:
    """Exponent k of y ≈ a n^k over n >= 3 (least squares in log-log)."""
    pts = [(np.log(n), np.log(y)) for n, y in zip(ns, ys, strict=True) if n >= 3 and y > 0]
    x, y = np.array(pts).T
    return float(np.polyfit(x, y, 1)[0])


INTRO = (
    "`make scaling` (`tools/scaling.py`) derives seeded random planar arms of n links, renders each into "
    "a crate of its own, compiles it in release and times each function over 1024 seeded states (median o"
    "f 15 repeats) through a generic harness over the crate's `Arm` trait (`tools/scaling_harness.rs`)."
)


def plot(rows: list[dict], out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.rcParams["svg.hashsalt"] = "hinfgen"  # deterministic SVG ids
    ns = [r["n"] for r in rows]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for f in TIMED:
        axes[0].loglog(ns, [r["ops"][f] for r in rows], "o-", label=f)
        axes[1].loglog(ns, [r["ns"][f] for r in rows], "o-", label=f)
    axes[0].loglog(
        ns,
        [RNEA_FLOPS_PER_LINK * n for n in ns],
        "k--",
        label=f"≈{RNEA_FLOPS_PER_LINK} n: planar recursive Newton–Euler (estimate)",
    )
    axes[0].set(xlabel="links n", ylabel="operations after CSE", title="Op count")
    axes[1].set(xlabel="links n", ylabel="ns per call", title="Generated Rust, time per call")
    for ax in axes:
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "scaling.svg", metadata={"Date": None})
    fig.savefig(out / "scaling.png", dpi=110, metadata={"Software": None})
    plt.close(fig)


def main() -> int:
    root = Path.cwd()
    if "--plot-only" in sys.argv:  # redraw docs/scaling.{svg,png} from docs/scaling.json
        plot(json.loads((root / "docs/scaling.json").read_text()), root / "docs")
        return 0
    if not (root / "target/release/hinfgen-codegen").exists():
        print("error: build the codegen first (`make build`)", file=sys.stderr)
        return 1
    work = Path(tempfile.mkdtemp(prefix="hinfgen-scaling-"))
    rows = []
    try:
        for n in NS:
            row = measure(n, work, root)
            print(
                f"n = {n}: derive {row['derive_s']:.2f} s, compile {row['compile_s']:.1f} s, "
                f"hinf_torque {row['ops']['hinf_torque']} ops, {row['ns']['hinf_torque']:.0f} ns",
                flush=True,
            )
            rows.append(row)
            if row["derive_s"] > DERIVE_LIMIT_S:
                print(f"derivation passed {DERIVE_LIMIT_S} s at n = {n}; stopping", flush=True)
                break
    finally:
        shutil.rmtree(work, ignore_errors=True)
    ns = [r["n"] for r in rows]
    docs = root / "docs"
    docs.mkdir(exist_ok=True)
    plot(rows, docs)
    lines = [
        "| n | derive [s] | IR [kB] | generated lines | compile [s] | "
        + " | ".join(f"{f} ops" for f in TIMED)
        + " | "
        + " | ".join(f"{f} [ns]" for f in TIMED)
        + " |",
        "|---|---|---|---|---|" + "---|" * (2 * len(TIMED)),
    ]
    for r in rows:
        lines.append(
            f"| {r['n']} | {r['derive_s']:.2f} | {r['ir_bytes'] / 1000:.0f} | {r['loc']} "
            f"| {r['compile_s']:.1f} | "
            + " | ".join(str(r["ops"][f]) for f in TIMED)
            + " | "
            + " | ".join(f"{r['ns'][f]:.0f}" for f in TIMED)
            + " |"
        )
    lines.append("")
    lines.append("Fitted growth exponents k (cost ∝ n^k, least squares over n ≥ 3):")
    lines.append("")
    lines.append("| quantity | k |")
    lines.append("|---|---|")
    for name, ys in [
        ("derive time", [r["derive_s"] for r in rows]),
        ("IR size", [r["ir_bytes"] for r in rows]),
        ("generated lines", [r["loc"] for r in rows]),
        ("compile time", [r["compile_s"] for r in rows]),
    ]:
        lines.append(f"| {name} | {fit(ns, ys):.2f} |")
    for f in TIMED:
        lines.append(f"| {f} ops | {fit(ns, [r['ops'][f] for r in rows]):.2f} |")
        lines.append(f"| {f} ns | {fit(ns, [r['ns'][f] for r in rows]):.2f} |")
    text = (
        "\n".join(["# Scaling with the number of links", "", INTRO, "", records.stamp("make scaling"), "", *lines])
        + "\n"
    )
    (docs / "scaling.md").write_text(text)
    (docs / "scaling.json").write_text(json.dumps(rows, indent=1, sort_keys=True) + "\n")
    print(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
