"""`make bench-python`: the extension's batched calls against a Python loop over Pinocchio and
against the same Rust called directly, into docs/bench-python.md.

For the Panda over 10^5 seeded states within its joint limits, per state [ns]:

- `arm.mass_matrix(Q)` and `arm.forward_dynamics(Q, QD, TAU)`, one batched call each (the GIL
  released, the loop in Rust over the arm's function table);
- the same Rust functions called directly on `[f64; 7]` arrays in a Rust loop, built with the
  extension (`hinfgen.time_rust`): the goal is the batched cost within 1.5x of it;
- the batched calls on one thread (`threads=1`) and split over every core (the default);
- a Python loop of single calls, `arm.mass_matrix(q)`, and a Python loop over `pin.crba` /
  `pin.aba` (what a NumPy user of Pinocchio writes);
- Pinocchio's own C++ per call in a C++ loop (bench/pinocchio/bench.cpp built for generic
  x86-64, as the extension is), in the same rounds.

Each time is the median of several rounds.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import hinfgen
import numpy as np
import pinocchio as pin

from tools import records
from tools.pinocchio_bench import write_model_file
from tools.pinocchio_check import pinocchio_q, shipped_model

ROOT = Path(__file__).resolve().parents[1]
RECORD = ROOT / "docs" / "bench-python.md"
STATES = 100_000
ROUNDS = 7
GOAL = 1.5
CPP_CALLS = 200_000

HEADER = """# The Python extension's speed

`make bench-python` times the extension `hinfgen` (python/, PyO3) on the Panda:
`tools/bench_python.py` says what is timed and how. The goal is a batched call's cost per state
within 1.5x of the Rust function called directly in a Rust loop.
"""


def median_ns(run: Callable[[], Any], rounds: int, per: int) -> float:
    """The median over rounds of the wall time of `run()` per one of its `per` items [ns]."""
    times = []
    for _ in range(rounds):
        t0 = time.perf_counter_ns()
        run()
        times.append((time.perf_counter_ns() - t0) / per)
    return statistics.median(times)


def panda_model() -> Any:
    """Pinocchio's Panda as the arm file builds it: the fingers locked at 0.02 m, the armature."""
    return shipped_model(ROOT / "design/arms/panda.toml", hinfgen.arm("panda").joints)


def pinocchio_cpp(binary: Path, model: Path, algo: str) -> float:
    """Pinocchio's C++ ns per call of `algo` in a C++ loop (bench/pinocchio/bench.cpp)."""
    out = subprocess.run([str(binary), str(model), algo, str(CPP_CALLS)], capture_output=True, text=True, check=True)
    return float(out.stdout.split()[0])


def time_case(
    arm: hinfgen.Arm,
    name: str,
    f: Callable[..., Any],
    args: tuple[Any, ...],
    pin_call: Callable[[int], Any],
    cpp: Callable[[], float],
    state: tuple[Any, Any, Any],
    loop: int,
) -> dict[str, float]:
    """ns per state of one function, each the median of interleaved rounds (so that a busy
    moment hits every column alike)."""
    out = np.empty((STATES, *np.shape(f(*(a[0] for a in args)))))
    cols: dict[str, list[float]] = {k: [] for k in ("direct", "into", "fresh", "cores", "touch", "cpp")}
    for _ in range(ROUNDS):
        cols["direct"].append(hinfgen.time_rust(arm, name, *state, rounds=1)[0])
        cols["into"].append(median_ns(lambda: f(*args, out=out, threads=1), 1, STATES))
        cols["fresh"].append(median_ns(lambda: f(*args, threads=1), 1, STATES))
        cols["cores"].append(median_ns(lambda: f(*args), 1, STATES))
        cols["touch"].append(median_ns(lambda: np.empty_like(out).fill(0.0), 1, STATES))
        cols["cpp"].append(cpp())
    t = {k: statistics.median(v) for k, v in cols.items()}
    t["single"] = median_ns(lambda: [f(*(a[i] for a in args)) for i in range(loop)], 3, loop)
    t["pin"] = median_ns(lambda: [pin_call(i) for i in range(loop)], 3, loop)
    return t


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--pinocchio", type=Path, required=True, help="bench/pinocchio/bench.cpp built for generic x86-64")
    cli = ap.parse_args()
    arm = hinfgen.arm("panda")
    c = arm.constants
    rng = np.random.default_rng(2026)
    n = arm.n
    q = rng.uniform(c["Q_MIN"], c["Q_MAX"], (STATES, n))
    qd = rng.normal(0.0, 1.0, (STATES, n))
    tau = rng.normal(0.0, 10.0, (STATES, n))
    model = panda_model()
    data = model.createData()
    model_file = write_model_file(model, ROOT / "target" / "pinocchio" / "panda-shipped.model")
    x = np.array([pinocchio_q(model, s) for s in q])
    loop = 10_000  # the Python loops: 10^4 states are enough for a per-call time
    rows = []
    results: dict[str, tuple[float, float, float]] = {}
    cases: list[tuple[str, str, Callable[..., Any], tuple[Any, ...], Callable[[int], Any]]] = [
        ("mass_matrix", "crba", arm.mass_matrix, (q,), lambda i: pin.crba(model, data, x[i])),
        (
            "forward_dynamics",
            "aba",
            arm.forward_dynamics,
            (q, qd, tau),
            lambda i: pin.aba(model, data, x[i], qd[i], tau[i]),
        ),
    ]
    cores = os.cpu_count() or 1
    for name, algo, f, args, pin_call in cases:

        def cpp(algo: str = algo) -> float:
            return pinocchio_cpp(cli.pinocchio, model_file, algo)

        t = time_case(
            arm,
            name,
            f,
            args,
            pin_call,
            cpp,
            (q, qd, tau),
            loop,
        )
        d = t["direct"]
        results[name] = (t["into"] / d, t["fresh"] / d, t["cores"] / d)
        rows.append(
            f"| `{name}` | {d:.0f} | {t['into']:.0f} (**{t['into'] / d:.2f}x**) "
            f"| {t['fresh']:.0f} ({t['fresh'] / d:.2f}x) "
            f"| {t['cores']:.0f} ({t['cores'] / d:.2f}x) | {t['touch']:.0f} | {t['single']:.0f} "
            f"| `pin.{algo}` {t['pin']:.0f} | `{algo}` {t['cpp']:.0f} ({t['cpp'] / d:.2f}x) |"
        )

    def verdict(k: int, what: str) -> str:
        return f"{what}: " + " and ".join(
            f"`{name}` {'meets' if r[k] <= GOAL else 'misses'} it ({r[k]:.2f}x)" for name, r in results.items()
        )

    body = "\n".join(
        [
            f"numpy {np.__version__}, Pinocchio {pin.__version__}, Python {sys.version.split()[0]}, "
            f"{records.tool_version(['rustc', '--version'])}, {records.tool_version(['g++', '--version'])}; the "
            "extension as `make` builds it (`maturin develop --release`) and Pinocchio's C++ "
            "(bench/pinocchio/bench.cpp, header-only from the `pin` wheel, `-O3`), both for generic x86-64. "
            f"Panda (n = {n}) as its arm file builds it, {STATES} seeded states within the joint limits; ns per "
            f"state, medians of {ROUNDS} interleaved rounds (the Python loops: 3 rounds of {loop} calls; the C++ "
            f"loop: {CPP_CALLS} calls over a pool of 64 states per round).",
            "",
            "| function | Rust direct | batched, one thread, into `out=` (/ Rust) | batched, one thread, new result "
            f"(/ Rust) | batched on {cores} cores, new result (/ Rust) | first touch of a new result "
            "| Python loop of `arm.f(q)` | Python loop of Pinocchio | Pinocchio's C++ loop (/ Rust) |",
            "|---|---|---|---|---|---|---|---|---|",
            *rows,
            "",
            f"Goal: the batched call within {GOAL}x of the Rust direct call. "
            f"{verdict(0, 'On one thread into `out=`')}. "
            f"{verdict(1, 'On one thread into a new array')}: that call also pays the first touch of the new "
            "array's memory (page faults and the kernel's zeroing: 392 bytes per state for a 7 x 7 matrix), "
            "timed alone as `np.empty_like(out).fill(0.0)`; the rest of the difference is the binding's loop: "
            "the function table's call through a pointer and each state's slices of the batch. "
            f"{verdict(2, f'Split over the {cores} cores (the default for 4096 states or more)')}.",
        ]
    )
    print(records.write(RECORD, "bench-python", "make bench-python", body))
    text = RECORD.read_text(encoding="utf-8")
    if not text.startswith("# "):
        RECORD.write_text(HEADER + "\n" + text, encoding="utf-8")


if __name__ == "__main__":
    main()
