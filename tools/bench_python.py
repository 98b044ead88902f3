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

import hinfgen
import numpy as np
import pinocchio as pin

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


def time_case(
    arm: hinfgen.Arm,
    name: str,
    f: Callable[..., Any],
    args: tuple[Any, ...],
    pin_call: Callable[[int], Any],
    state: tuple[Any, Any, Any],
    loop: int,
) -> tuple[float, ...]:
    """ns per state of one function: the Rust direct call, the batched call into `out=` and into
    a new array, the first touch of a new array, a Python loop of single calls, and a Python loop
    of Pinocchio's call."""
    out = np.empty((STATES, *np.shape(f(*(a[0] for a in args)))))
    fresh, into, direct, touch = [], [], [], []
    for _ in range(ROUNDS):  # interleaved, so that a busy moment hits every column alike
        fresh.append(median_ns(lambda: f(*args), 1, STATES))
        into.append(median_ns(lambda: f(*args, out=out), 1, STATES))
        direct.append(hinfgen.time_rust(arm, name, *state, rounds=1)[0])
        touch.append(median_ns(lambda: np.empty_like(out).fill(0.0), 1, STATES))
    single = median_ns(lambda: [f(*(a[i] for a in args)) for i in range(loop)], 3, loop)
    pinocchio = median_ns(lambda: [pin_call(i) for i in range(loop)], 3, loop)
    return (*(statistics.median(v) for v in (direct, into, fresh, touch)), single, pinocchio)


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
    for name, algo, f, args, pin_call in cases:
        times = time_case(arm, name, f, args, pin_call, (q, qd, tau), loop)
        t_direct, t_into, t_fresh, t_touch, t_single, t_pin = times
        results[name] = t_into / t_direct
        rows.append(
            f"| `{name}` | {t_direct:.0f} | {t_into:.0f} (**{t_into / t_direct:.2f}x**) | "
            f"{t_fresh:.0f} ({t_fresh / t_direct:.2f}x) | {t_touch:.0f} | {t_single:.0f} | `pin.{algo}` {t_pin:.0f} "
            f"| {cpp[name]} (Rust {cpp[name + '_rust']}) |"
        )
    verdict = " and ".join(f"`{k}` {'meets' if v <= GOAL else 'misses'} it ({v:.2f}x)" for k, v in results.items())
    body = "\n".join(
        [
            f"numpy {np.__version__}, Pinocchio {pin.__version__}, Python {sys.version.split()[0]}, "
            f"{records.tool_version(['rustc', '--version'])}; the extension as `make` builds it "
            "(`maturin develop --release`, generic x86-64). "
            f"Panda (n = {n}), {STATES} seeded states within the joint limits; ns per state, medians of "
            f"{ROUNDS} interleaved rounds (the Python loops: 3 rounds of {loop} calls).",
            "",
            "| function | Rust direct | batched into `out=` (/ Rust) | batched, new result (/ Rust) "
            "| first touch of a new result | Python loop of `arm.f(q)` | Python loop of Pinocchio "
            "| Pinocchio C++ (bench-pinocchio) |",
            "|---|---|---|---|---|---|---|---|",
            *rows,
            "",
            f"Goal: the batched call within {GOAL}x of the Rust direct call; into a reused result array "
            f"(`out=`), {verdict}. A call that returns a new array also pays the first touch of its "
            "memory (page faults: 392 bytes per state for a 7 x 7 matrix), timed alone as "
            "`np.empty_like(out).fill(0.0)`; "
            "the rest of the difference is the flat layout of the function table and the transpose "
            "into NumPy's row-major matrix. The last column is quoted from docs/bench-pinocchio.md "
            f"(written {cpp['date']}): Pinocchio's C++ in a C++ loop and the generated Rust, both built "
            "for x86-64-v3 with FMA, another run on another build; Pinocchio's Python bindings have no "
            "batched `crba` or `aba`, so its C++ cost cannot be timed from Python.",
        ]
    )
    print(records.write(RECORD, "bench-python", "make bench-python", body))
    text = RECORD.read_text(encoding="utf-8")
    if not text.startswith("# "):
        RECORD.write_text(HEADER + "\n" + text, encoding="utf-8")


if __name__ == "__main__":
    main()
