"""`make bench-pinocchio`: the generated Rust against Pinocchio's C++ on the same robots.

    python -m tools.pinocchio_bench --arm-files DIR   # the arm files of the benchmark's chains
    python -m tools.pinocchio_bench                   # the measurement, into docs/bench-pinocchio.md

The robots: the shipped UR5, Panda and SO-101, and `CHAINS`, test robots of the Pinocchio
cross-check with rotated joint frames (tools/pinocchio_check.py), most of them serial chains cut
from other robots of example-robot-data. `make bench-pinocchio` derives each chain from its arm
file with design/ and renders its module with `hinfgen-codegen --module`, as `make ARM=` would.

Pinocchio is compiled header-only from the pip wheel `pin` (Eigen from `cmeel-eigen`) at -O3
-march=x86-64-v3; its model is the reduced URDF model of the arm (for a shipped arm, from its arm
file; for a chain, the cross-check's), written out as numbers (target/pinocchio/<robot>.model) so
no parser is linked. For each pair of functions this measures, in one session:

- instructions per call with `valgrind --tool=callgrind`: (count at CALLS − count at 0) / CALLS;
- ns per call: the C++ and the Rust driver alternate, ROUNDS times each, and the median is kept;
  each run makes about INSTRUCTIONS_PER_RUN of Pinocchio's instructions (within the call limits).
"""

from __future__ import annotations

import argparse
import json
import re
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from . import records
from .pinocchio_check import CUT_CHAINS, arm_file, pinocchio_model, shipped_model
from .records import tool_version

OUT = Path("target/pinocchio")
CXX_BIN = OUT / "pinocchio_bench"
RUST_BIN = OUT / "rust" / "release" / "typed_driver"  # generic x86-64, as every other benchmark
# target-cpu=x86-64-v3, Pinocchio's ISA; without LLVM's SLP vectorizer, whose `vmovq xmm, xmm`
# (VEX 66 0F D6) valgrind 3.19 cannot decode, so that one binary gives both ns and instructions
RUST_V3_BIN = OUT / "rust-v3" / "release" / "typed_driver"
ROOT = Path(__file__).resolve().parent.parent
SHIPPED = ("ur5", "panda", "so101")
# The rows with the three separate derivative functions: the shipped arms the driver has them for.
SEPARATE = ("ur5", "panda")
# Test robots with rotated joint frames: two arms of example-robot-data and the chains cut from
# its other robots.
CHAINS = ("kinova", "xarm7", *CUT_CHAINS)
# Pinocchio's algorithm -> the generated function doing the same job.
PAIRS = (
    ("rnea", "inverse_dynamics"),
    ("crba", "mass_matrix"),
    ("aba", "forward_dynamics"),
    ("gravity", "gravity"),
    ("nle", "coriolis_vector"),
    ("coriolis", "coriolis_matrix"),
    # what one Pinocchio call leaves in Data: ∂ID/∂q, ∂ID/∂q̇ and M; ∂FD/∂q, ∂FD/∂q̇ and M⁻¹, in one
    # generated call and in three
    ("rnea_derivatives", "inverse_dynamics_derivatives"),
    ("rnea_derivatives", "inverse_dynamics_dq+inverse_dynamics_dqd+mass_matrix"),
    ("aba_derivatives", "forward_dynamics_derivatives"),
    ("aba_derivatives", "forward_dynamics_dq+forward_dynamics_dqd+mass_matrix_inverse"),
)
PIN_NAMES = {
    "rnea": "rnea",
    "crba": "crba",
    "aba": "aba",
    "gravity": "computeGeneralizedGravity",
    "nle": "nonLinearEffects",
    "coriolis": "computeCoriolisMatrix",
    "rnea_derivatives": "computeRNEADerivatives",
    "aba_derivatives": "computeABADerivatives",
}
ROUNDS = 9
INSTRUCTIONS_PER_RUN = 1e9
TIMED_CALLS = (10_000, 200_000)
CALLS = 2000
GOAL = 5.0

_KINDS = {
    "JointModelRX": "RX",
    "JointModelRY": "RY",
    "JointModelRZ": "RZ",
    "JointModelRevoluteUnaligned": "R",
    "JointModelPX": "PX",
    "JointModelPY": "PY",
    "JointModelPZ": "PZ",
    "JointModelPrismaticUnaligned": "P",
    "JointModelRUBX": "RUBX",
    "JointModelRUBY": "RUBY",
    "JointModelRUBZ": "RUBZ",
    "JointModelRevoluteUnboundedUnaligned": "RUB",
}


def write_model(robot: str) -> Path:
    """The reduced Pinocchio model of `robot`, written for bench/pinocchio/bench.cpp."""
    if robot in SHIPPED:
        from design import config

        path = ROOT / "design" / "arms" / f"{robot}.toml"
        chain = config.load(path).chain
        assert chain is not None
        model = shipped_model(path, [j.name for j in chain.joints])
    else:
        model = pinocchio_model(robot)
    return write_model_file(model, OUT / f"{robot}.model")


def write_model_file(model: Any, path: Path) -> Path:
    """A Pinocchio model as one line per joint (see bench/pinocchio/bench.cpp)."""
    lines = []
    for j in range(1, model.njoints):
        short = model.joints[j].shortname()
        axis = np.zeros(3)
        if _KINDS[short] in ("R", "P", "RUB"):
            axis = np.asarray(model.joints[j].extract().axis, dtype=float)
        pl, body = model.jointPlacements[j], model.inertias[j]
        inertia = np.asarray(body.inertia)
        values = [
            *axis,
            *np.asarray(pl.rotation).ravel(),
            *np.asarray(pl.translation),
            body.mass,
            *np.asarray(body.lever),
            inertia[0, 0],
            inertia[1, 1],
            inertia[2, 2],
            inertia[0, 1],
            inertia[0, 2],
            inertia[1, 2],
        ]
        lines.append(_KINDS[short] + " " + " ".join(repr(float(v)) for v in values))
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


# The Coriolis matrix's derivations design/ measures on every chain (design/dynamics.py), as the
# IR labels them, and what each is.
CORIOLIS = (
    ("christoffel_m", "Christoffel sum of the CRBA's M, ½ (Ṁ + J − Jᵀ)"),
    ("rnea_jacobian", "½ ∂(C q̇)/∂q̇ of the RNEA"),
    ("body_factorisation", "Echeandia–Wensing body factorisation"),
)
CHAINS_IR = OUT / "chains" / "ir"  # where `make bench-pinocchio` derives the chains


def coriolis_rows(robots: list[str]) -> list[str]:
    """Per robot the operations after CSE of each Coriolis-matrix derivation, from its IR's
    record of the candidates (the cheapest is the one shipped, in bold)."""
    rows = [
        "| robot | n | " + " | ".join(f"`{label}`: {what}" for label, what in CORIOLIS) + " |",
        "|---|---|" + "---|" * len(CORIOLIS),
    ]
    for robot in robots:
        path = ROOT / "design" / "ir" / f"{robot}.json" if robot in SHIPPED else CHAINS_IR / f"{robot}.json"
        doc = json.loads(path.read_text(encoding="utf-8"))
        spec = next(f for f in doc["functions"] if f["name"] == "coriolis_matrix")
        ops: dict[str, int] = spec["alternatives"]
        best = min(ops.values())
        cells = [f"**{ops[k]}**" if ops[k] == best else str(ops[k]) for k, _ in CORIOLIS]
        rows.append(f"| {robot} | {doc['arm']['n']} | " + " | ".join(cells) + " |")
    return rows


def ns_per_call(cmd: list[str]) -> float:
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout.split()
    return float(out[0])


def instructions(cmd: list[str], tmp: Path) -> int:
    r = subprocess.run(
        ["valgrind", "--tool=callgrind", f"--callgrind-out-file={tmp / 'cg.out'}", *cmd],
        capture_output=True,
        text=True,
        check=True,
    )
    m = re.search(r"Collected : (\d+)", r.stderr)
    assert m is not None, r.stderr
    return int(m.group(1))


def timed_calls(instructions_per_call: float) -> int:
    """Calls per timing run: about INSTRUCTIONS_PER_RUN, within TIMED_CALLS."""
    lo, hi = TIMED_CALLS
    return int(min(hi, max(lo, INSTRUCTIONS_PER_RUN / max(instructions_per_call, 1.0))))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--arm-files", type=Path, metavar="DIR", help="write the arm files of CHAINS into DIR and stop")
    ap.add_argument("--rounds", type=int, default=ROUNDS, help=f"interleaved timing rounds (default {ROUNDS})")
    ap.add_argument("robots", nargs="*", help="robots to measure (default: all; a subset is printed, not recorded)")
    args = ap.parse_args()
    if args.arm_files is not None:
        args.arm_files.mkdir(parents=True, exist_ok=True)
        for name in CHAINS:
            arm_file(args.arm_files, name)
        return 0
    robots = args.robots or [*SHIPPED, *CHAINS]
    unknown = [r for r in robots if r not in (*SHIPPED, *CHAINS)]
    if unknown:
        known = ", ".join((*SHIPPED, *CHAINS))
        print(f"error: robot {unknown[0]!r}: not benchmarked (robots: {known})", file=sys.stderr)
        return 2
    rounds = args.rounds
    for binary in (CXX_BIN, RUST_BIN, RUST_V3_BIN):
        if not binary.exists():
            print(f"error: {binary} is missing: run `make bench-pinocchio`", file=sys.stderr)
            return 1
    rows = [
        "| robot | n | Pinocchio | generated | ns per call: Pinocchio / generated = **speed-up** "
        "(generic build) | instructions per call: Pinocchio / generated = **ratio** (generic build) |",
        "|---|---|---|---|---|---|",
    ]
    # robot -> [(the lower of the two ratios, the generated function)]
    ratios: dict[str, list[tuple[float, str]]] = {}
    joints: dict[str, int] = {}
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        for robot in robots:
            model = str(write_model(robot))
            joints[robot] = sum(1 for _ in open(model, encoding="utf-8"))
            extra = (("generic", RUST_BIN),) if robot in SHIPPED else ()
            for pin_fn, ours in PAIRS:
                if "+" in ours and robot not in SEPARATE:
                    continue

                def cxx(calls: int, pin_fn: str = pin_fn, model: str = model) -> list[str]:
                    return [str(CXX_BIN), model, pin_fn, str(calls)]

                def rust(calls: int, binary: Path, ours: str = ours, robot: str = robot) -> list[str]:
                    return [str(binary), robot, ours, str(calls)]

                ir_pin = (instructions(cxx(CALLS), tmp) - instructions(cxx(0), tmp)) / CALLS
                ir = {
                    k: (instructions(rust(CALLS, b), tmp) - instructions(rust(0, b), tmp)) / CALLS
                    for k, b in (("v3", RUST_V3_BIN), *extra)
                }
                calls = timed_calls(ir_pin)
                times: dict[str, list[float]] = {"pin": [], "v3": [], **{k: [] for k, _ in extra}}
                for _ in range(rounds):  # interleaved, so load changes hit every side alike
                    times["pin"].append(ns_per_call(cxx(calls)))
                    times["v3"].append(ns_per_call(rust(calls, RUST_V3_BIN)))
                    for k, b in extra:
                        times[k].append(ns_per_call(rust(calls, b)))
                ns = {k: statistics.median(v) for k, v in times.items()}

                def generic(a: float, of: dict[str, float]) -> str:
                    return f" ({a / of['generic']:.1f}×)" if "generic" in of else ""

                if "+" not in ours:  # the goal is per generated function
                    low = min(ns["pin"] / ns["v3"], ir_pin / ir["v3"])
                    ratios.setdefault(robot, []).append((low, ours))
                rows.append(
                    f"| {robot} | {joints[robot]} | `{PIN_NAMES[pin_fn]}` | `{'` + `'.join(ours.split('+'))}` | "
                    f"{ns['pin']:.0f} / {ns['v3']:.0f} = **{ns['pin'] / ns['v3']:.1f}×**{generic(ns['pin'], ns)} | "
                    f"{ir_pin:.0f} / {ir['v3']:.0f} = **{ir_pin / ir['v3']:.1f}×**{generic(ir_pin, ir)} |"
                )
                print(rows[-1], flush=True)
    summary = [
        f"| robot | n | smallest ratio (the lower of time and instructions) | generated functions below {GOAL:.0f}× |",
        "|---|---|---|---|",
    ]
    for robot, rs in ratios.items():
        smallest = min(rs)
        below = ", ".join(f"`{name}` {r:.1f}×" for r, name in rs if r < GOAL) or "none"
        summary.append(f"| {robot} | {joints[robot]} | {smallest[0]:.1f}× (`{smallest[1]}`) | {below} |")
    print("\n".join(summary))
    if args.robots:
        return 0
    failing = sum(1 for rs in ratios.values() if min(rs)[0] < GOAL)
    verdict = (
        f"{len(ratios)} robots; {len(ratios) - failing} have every generated function at or above {GOAL:.0f}× "
        f"Pinocchio's algorithm in both time and instructions, {failing} do not."
    )
    intro = (
        f"{tool_version(['g++', '--version'])}, {tool_version(['rustc', '--version'])}, "
        f"{tool_version(['valgrind', '--version'])}. Both sides for one ISA: Pinocchio 4.1.0 header-only at "
        "`-O3 -march=x86-64-v3` (AVX2, FMA; GCC contracts a·b + c into FMA by default), the generated Rust at "
        "`--release` with `-C target-cpu=x86-64-v3 -C no-vectorize-slp` (its `math::mul_add` is one FMA there). "
        "The SLP vectorizer is off in that build because valgrind 3.19 cannot decode one AVX move it emits "
        "(`vmovq xmm, xmm`, VEX 66 0F D6), so that one binary gives both columns. The parentheses are the Rust "
        "built for generic x86-64 (no FMA: `mul_add` is a separate product and sum), as in every other "
        "table. ns: medians of "
        f"{rounds} interleaved runs over a pool of seeded states, each run about {INSTRUCTIONS_PER_RUN:.0e} of "
        f"Pinocchio's instructions ({TIMED_CALLS[0]}–{TIMED_CALLS[1]} calls), each library "
        "called as its users call it (`pinocchio::crba(model, data, q)`; `panda::mass_matrix(&q)`, whose whole "
        "result goes through `black_box`), the dispatch on the function's name outside the timed loop; instructions: "
        f"callgrind, ({CALLS} calls − 0 calls) / {CALLS}. `coriolis_vector` is C(q, q̇) q̇ alone, the same RNEA "
        "pass `nonLinearEffects` makes with gravity. Both sides of a derivative row compute the same matrices: "
        "`computeRNEADerivatives` leaves ∂τ/∂q, ∂τ/∂q̇ and M = ∂τ/∂q̈ in `Data`, as `inverse_dynamics_derivatives` "
        "returns them, and `computeABADerivatives` ∂q̈/∂q, ∂q̈/∂q̇ and M⁻¹ = ∂q̈/∂τ, as "
        "`forward_dynamics_derivatives` does (τ is the pool's q̈ entry); the rows with three generated functions "
        "call the separate ones, each repeating the kinematics the others made. The robots: the shipped UR5, "
        "Panda and SO-101 (generated/), and test robots of the Pinocchio cross-check with rotated joint frames "
        "(tools/pinocchio_check.py), each derived by design/ from the arm file `python -m tools.pinocchio_bench "
        "--arm-files` writes and rendered by `hinfgen-codegen --module`, as a user's arm is; the generic build "
        "(parentheses) is measured on the shipped arms only."
    )
    coriolis_intro = (
        "The Coriolis matrix by each of its derivations, in operations after CSE: design/ derives all three "
        "for every arm and ships the cheapest (in bold), on the chains in the frames the arm's recursions run "
        "in (MDH or the URDF's, as its report states); the numbers are the IR's record of the candidates."
    )
    print(
        records.write(
            records.DOCS / "bench-pinocchio.md",
            "bench-pinocchio",
            "make bench-pinocchio",
            "\n".join([intro, "", *summary, "", verdict, "", *rows, "", coriolis_intro, "", *coriolis_rows(robots)]),
        )
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
