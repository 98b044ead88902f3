"""One-off comparison: the paper run in hinfgen's Rust simulator against SciPy's solve_ivp with
the same model evaluated through CasADi in Python.

The run: paper_2link, the H∞ law (r = 1), T_d = [-10, 20] N m, no friction (the smooth,
disturbance-only case), the paper's cubic, 1 s. Both are compared at matched accuracy: the
final state must agree with a tight SciPy reference (DOP853, rtol 1e-10) to 1e-8 rad.

    make bench-scipy      (builds the Rust binary first)
"""

from __future__ import annotations

import subprocess
import time

import casadi as ca
import numpy as np
from scipy.integrate import solve_ivp

from design import config, functions

from . import records

TD = np.array([-10.0, 20.0])
DEG = np.pi / 180.0
Q0, QF, TF = np.array([10.0, 15.0]) * DEG, np.array([75.0, 65.0]) * DEG, 1.0
MATCH = 1e-8  # [rad]


def reference(t: float):
    s = min(max(t / TF, 0.0), 1.0)
    inside = 0.0 <= t < TF
    d = QF - Q0
    return (Q0 + d * (3 * s**2 - 2 * s**3), d * (6 * s - 6 * s**2) / TF * inside, d * (6 - 12 * s) / TF**2 * inside)


def main() -> int:
    design = functions.build(config.load("design/arms/paper_2link.toml"))
    fn = {s.function.name(): s.function for s in design.functions}
    fd, hinf = fn["forward_dynamics"], fn["hinf_torque"]
    ctl, p = design.config.controller, design.p
    gains = (ctl.kp, ctl.kv, p[2:, :2], p[2:, 2:], design.certificate.r)  # the design the law takes

    def rhs(t, y):
        q, qd = y[:2], y[2:]
        qr, qdr, qddr = reference(t)
        tau = np.array(hinf(q, qd, qr, qdr, qddr, *gains)).ravel()
        qdd = np.array(fd(q, qd, tau - TD)).ravel()
        return np.concatenate([qd, qdd])

    y0 = np.concatenate([Q0, [0.0, 0.0]])
    ref = solve_ivp(rhs, (0.0, TF), y0, method="DOP853", rtol=1e-10, atol=1e-12)
    q_ref = ref.y[:2, -1]

    # The loosest RK45 tolerance that still matches the reference to 1e-8 rad.
    chosen = None
    for rtol in [1e-6, 1e-7, 1e-8, 1e-9, 1e-10]:
        sol = solve_ivp(rhs, (0.0, TF), y0, method="RK45", rtol=rtol, atol=rtol * 1e-2)
        if np.max(np.abs(sol.y[:2, -1] - q_ref)) <= MATCH:
            chosen = rtol
            break
    times = []
    for _ in range(5):
        t0 = time.perf_counter()
        sol = solve_ivp(rhs, (0.0, TF), y0, method="RK45", rtol=chosen, atol=chosen * 1e-2)
        times.append(time.perf_counter() - t0)
    scipy_time = float(np.median(times))
    scipy_err = float(np.max(np.abs(sol.y[:2, -1] - q_ref)))

    def rust(step: float) -> tuple[float, float]:
        out = subprocess.run(
            [
                "./target/release/hinfgen",
                "run",
                "--arm",
                "paper_2link",
                "--controller",
                "hinf",
                "--friction",
                "none",
                "--td=-10,20",
                "--horizon",
                "1",
                "--step",
                f"{step:g}",
                "--repeat",
                "50",
            ],
            capture_output=True,
            text=True,
            check=True,
        ).stdout
        wall = float(out.split("median wall time per run: ")[1].split(" s")[0])
        q = np.array([float(x) for x in out.split("final q: ")[1].split(",")])
        return wall, float(np.max(np.abs(q - q_ref)))

    default_time, default_err = rust(1e-4)
    # The largest RK4 step (dividing t_f) that still matches the reference to 1e-8 rad.
    matched = [(h, *rust(h)) for h in (5e-3, 2e-3, 1e-3, 5e-4)]
    h_m, rust_time, rust_err = next((m for m in matched if m[2] <= MATCH), (1e-4, default_time, default_err))

    rows = [
        "| simulator | settings | final-state error vs reference [rad] | wall time [s] | SciPy / this |",
        "|---|---|---|---|---|",
        f"| SciPy solve_ivp + CasADi (Python) | RK45, rtol {chosen:g}, atol {chosen * 1e-2:g}, {sol.nfev} RHS calls "
        f"| {scipy_err:.2e} | {scipy_time:.4f} | 1 |",
        f"| hinfgen (Rust), default step | RK4, h = 1e-4 s, 10000 steps | {default_err:.2e} | {default_time:.3e} "
        f"| {scipy_time / default_time:.0f} |",
        f"| hinfgen (Rust), matched accuracy | RK4, h = {h_m:g} s, {round(1 / h_m)} steps | {rust_err:.2e} "
        f"| {rust_time:.3e} | {scipy_time / rust_time:.0f} |",
        "",
        f"reference: DOP853 at rtol 1e-10, atol 1e-12; match: {MATCH:g} rad; casadi {ca.__version__}; "
        "medians of 50 (Rust) and 5 (SciPy) runs in one invocation.",
    ]
    print(records.write(records.DOCS / "bench-scipy.md", "bench-scipy", "make bench-scipy", "\n".join(rows)))
    return 0 if rust_err <= MATCH and scipy_err <= MATCH and default_err <= MATCH else 1


if __name__ == "__main__":
    raise SystemExit(main())
