"""`make bench-python`: the extension's batched calls against a Python loop over Pinocchio and
against the same Rust called directly, into docs/bench-python.md.

For the Panda over 10^5 seeded states within its joint limits, per state [ns]:

- `arm.mass_matrix(Q)` and `arm.forward_dynamics(Q, QD, TAU)`, one batched call each (the GIL
  released, the loop in Rust over the arm's function table);
- the same Rust functions called directly on `[f64; 7]` arrays in a Rust loop, built with the
  extension (`hinfgen.time_rust`): the goal is the batched cost within 1.5x of it;
- a Python loop of single calls, `arm.mass_matrix(q)`, and a Python loop over `pin.crba` /
  `pin.aba` (what a NumPy user of Pinocchio writes);
- Pinocchio's own C++ per call, from docs/bench-pinocchio.md (`make bench-pinocchio`: a C++ loop,
  another run and another build, quoted as recorded there; Pinocchio's Python bindings have no
  batched crba or aba to time here).

Each time is the median of several rounds.
"""

from __future__ import annotations

import re
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin

import hinfgen
from tools import records
from tools.pinocchio_check import pinocchio_q, shipped_model

ROOT = Path(__file__).resolve().parents[1]
RECORD = ROOT / "docs" / "bench-python.md"
STATES = 100_000
ROUNDS = 7
GOAL = 1.5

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


def pinocchio_cpp() -> dict[str, str]:
    """Pinocchio's C++ ns per call on the Panda from docs/bench-pinocchio.md's record, with its date."""
    text = (ROOT / "docs" / "bench-pinocchio.md").read_text(encoding="utf-8")
    date = re.search(r"Written by `make bench-pinocchio` on (\S+),", text)
    out = {"date": date.group(1) if date else "?"}
    for algo, name in (("crba", "mass_matrix"), ("aba", "forward_dynamics")):
        row = re.search(rf"\| panda \| `{algo}` \| `{name}` \| (\d+) / (\d+) =", text)
        out[name] = row.group(1) if row else "?"
        out[name + "_rust"] = row.group(2) if row else "?"
    return out


def main() -> None:
    arm = hinfgen.arm("panda")
    c = arm.constants
    rng = np.random.default_rng(2026)
    n = arm.n
    q = rng.uniform(c["Q_MIN"], c["Q_MAX"], (STATES, n))
    qd = rng.normal(0.0, 1.0, (STATES, n))
    tau = rng.normal(0.0, 10.0, (STATES, n))
    model = panda_model()
    data = model.createData()
    x = np.array([pinocchio_q(model, s) for s in q])
    loop = 10_000  # the Python loops: 10^4 states are enough for a per-call time
    rows = []
    cpp = pinocchio_cpp()
    results: dict[str, float] = {}
    for name, batched, native, py_single, pin_loop in (
        (
            "mass_matrix",
            lambda: arm.mass_matrix(q),
            "mass_matrix",
            lambda: [arm.mass_matrix(q[i]) for i in range(loop)],
            lambda: [pin.crba(model, data, x[i]) for i in range(loop)],
        ),
        (
            "forward_dynamics",
            lambda: arm.forward_dynamics(q, qd, tau),
            "forward_dynamics",
            lambda: [arm.forward_dynamics(q[i], qd[i], tau[i]) for i in range(loop)],
            lambda: [pin.aba(model, data, x[i], qd[i], tau[i]) for i in range(loop)],
        ),
    ):
        t_batched = median_ns(batched, ROUNDS, STATES)
        t_native = statistics.median(hinfgen.time_rust(arm, native, q, qd, tau, ROUNDS))
        t_single = median_ns(py_single, 3, loop)
        t_pin = median_ns(pin_loop, 3, loop)
        results[name] = t_batched / t_native
        algo = "crba" if name == "mass_matrix" else "aba"
        rows.append(
            f"| `{name}` | {t_batched:.0f} | {t_native:.0f} | **{t_batched / t_native:.2f}x** | {t_single:.0f} "
            f"| `pin.{algo}` {t_pin:.0f} | {cpp[name]} (Rust {cpp[name + '_rust']}) |"
        )
    verdict = " and ".join(
        f"`{k}` {'meets' if v <= GOAL else 'misses'} it ({v:.2f}x)" for k, v in results.items()
    )
    body = "\n".join(
        [
            f"numpy {np.__version__}, Pinocchio {pin.__version__}, Python {sys.version.split()[0]}, "
            f"{records.tool_version(['rustc', '--version'])}; the extension built by `make` "
            "(`maturin develop --release`, generic x86-64). "
            f"Panda (n = {n}), {STATES} seeded states within the joint limits; ns per state, medians of "
            f"{ROUNDS} rounds (the Python loops: 3 rounds of {loop} calls).",
            "",
            "| function | batched `arm.f(Q)` | Rust direct | batched / Rust | Python loop of `arm.f(q)` "
            "| Python loop of Pinocchio | Pinocchio C++ (bench-pinocchio) |",
            "|---|---|---|---|---|---|---|",
            *rows,
            "",
            f"Goal: batched within {GOAL}x of the Rust direct call; {verdict}. The last column is quoted "
            f"from docs/bench-pinocchio.md (written {cpp['date']}): Pinocchio's C++ in a C++ loop and the "
            "generated Rust, both built for x86-64-v3 with FMA, so it is not this run's machine state or "
            "this build's ISA; Pinocchio's Python bindings offer no batched `crba` or `aba`, so its C++ "
            "cost cannot be timed from Python.",
        ]
    )
    print(records.write(RECORD, "bench-python", "make bench-python", body))
    text = RECORD.read_text(encoding="utf-8")
    if not text.startswith("# "):
        RECORD.write_text(HEADER + "\n" + text, encoding="utf-8")


if __name__ == "__main__":
    main()
