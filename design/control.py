"""The tracking laws: the error system, its Lyapunov matrix P, and the law table `LAWS`.

The laws are those of the paper "Tracking control of robots using Global H∞ robust control":
computed torque (its eq. 7), the H∞ auxiliary input (eq. 8) and the H∞ law (eq. 9). The
mathematics, with the weight r, is in docs/hinf.md.

Each row of `LAWS` is one generated controller function: its name, its doc, the signals it
reads, the signal it returns and its torque, written on a `Derivation` of the arm's model and on
the design (`Gains`), which every law takes at run time after its signals (`DESIGN_PORTS`).
design/functions.py builds every row from every derivation the model has and ships the
cheapest, and takes the benchmarked ones from it: no other design file lists the laws. A new
law is one row here (its generated function then reaches the IR, the reference evaluations and
codegen's interface).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import casadi as ca
import numpy as np
import scipy.linalg

from . import facts
from .model import ldlt_solve

LYAPUNOV_RTOL = 1e-10


def error_system(kp: np.ndarray, kv: np.ndarray) -> np.ndarray:
    """A = [[0, I], [−K_p, −K_v]] of ẋ = A x + g(q) u − g(q) w, x = [e; ė]."""
    n = kp.shape[0]
    return np.block([[np.zeros((n, n)), np.eye(n)], [-kp, -kv]])


def lyapunov_residual(p: np.ndarray, a: np.ndarray, q: np.ndarray) -> float:
    """‖P A + Aᵀ P + Q‖_F / ‖Q‖_F."""
    return float(np.linalg.norm(p @ a + a.T @ p + q) / np.linalg.norm(q))


def solve_lyapunov(a: np.ndarray, q: np.ndarray) -> np.ndarray:
    """P with P A + Aᵀ P = −Q, checked by its residual and by P ≻ 0.

    scipy solves a X + X aᴴ = q, so it is called with a = Aᵀ and q = −Q.
    """
    p: np.ndarray = scipy.linalg.solve_continuous_lyapunov(a.T, -q)
    p = 0.5 * (p + p.T)
    res = lyapunov_residual(p, a, q)
    if not res <= LYAPUNOV_RTOL:
        raise ArithmeticError(f"Lyapunov solve inaccurate: relative residual {res:.3g} > {LYAPUNOV_RTOL}")
    lam = float(np.linalg.eigvalsh(p).min())
    if lam <= 0.0:
        raise ArithmeticError(f"Lyapunov solution not positive definite: smallest eigenvalue {lam:.6g}")
    return p


def hinf_auxiliary(m: ca.SX, e: ca.SX, ed: ca.SX, p21: ca.SX, p22: ca.SX, r: ca.SX) -> ca.SX:
    """Eq. (8) with the weight r of docs/hinf.md: u = (1/r) M⁻¹ (P₂₁ e + P₂₂ ė), by an unrolled LDLᵀ solve."""
    rhs = (ca.mtimes(p21, e) + ca.mtimes(p22, ed)) / r
    return ldlt_solve(m, rhs)


@dataclass(frozen=True)
class Signal:
    """An input or the output of a law's function: n values, one per joint."""

    name: str  # the port's name, and the Rust argument's
    unit: str
    doc: str


Q = Signal("q", "rad", "measured joint angles")
QD = Signal("qd", "rad/s", "measured joint velocities")
Q_REF = Signal("q_ref", "rad", "reference joint angles")
QD_REF = Signal("qd_ref", "rad/s", "reference joint velocities")
QDD_REF = Signal("qdd_ref", "rad/s^2", "reference joint accelerations")
E = Signal("e", "rad", "tracking error q_ref − q")
ED = Signal("ed", "rad/s", "velocity error qd_ref − qd")
TAU = Signal("tau", "N m", "joint torques")
U = Signal("u", "N m", "auxiliary torque")


@dataclass(frozen=True)
class Signals:
    """The symbols (n × 1 SX each) a law reads, by the name of its `Signal`."""

    q: ca.SX
    qd: ca.SX
    q_ref: ca.SX
    qd_ref: ca.SX
    qdd_ref: ca.SX
    e: ca.SX  # a symbol of its own: the error a law given e, ė reads
    ed: ca.SX
    err: ca.SX  # q_ref − q, the error a law given the reference forms
    errd: ca.SX  # qd_ref − qd

    def of(self, signal: Signal) -> ca.SX:
        symbol: ca.SX = getattr(self, signal.name)
        return symbol


def signals(q: ca.SX, qd: ca.SX) -> Signals:
    """The law signals over the model's measured q and q̇."""
    n = q.shape[0]
    q_ref, qd_ref, qdd_ref = ca.SX.sym("q_ref", n), ca.SX.sym("qd_ref", n), ca.SX.sym("qdd_ref", n)
    e, ed = ca.SX.sym("e", n), ca.SX.sym("ed", n)
    return Signals(q, qd, q_ref, qd_ref, qdd_ref, e, ed, q_ref - q, qd_ref - qd)


@dataclass(frozen=True)
class Derivation:
    """One derivation of the arm's model at the measured q, q̇, on which every law is written."""

    label: str  # as the function's alternatives record it
    how: str  # the sentence the function's doc adds
    mass_matrix: ca.SX  # M(q) (n × n) [kg m²]
    coriolis_vector: ca.SX  # C(q, q̇) q̇ (n × 1) [N m]
    gravity: ca.SX  # G(q) (n × 1) [N m]
    inverse_dynamics: Callable[[ca.SX], ca.SX]  # q̈ (n × 1) [rad/s²] ↦ τ = M q̈ + C q̇ + G [N m]


@dataclass(frozen=True)
class Gains:
    """The controller design a law reads: symbols, which become the generated functions' runtime
    arguments (the crate's `Design` struct, design/facts.toml); the designed values are exported
    as constants beside them."""

    kp: ca.SX  # K_p (n × n) [1/s²]
    kv: ca.SX  # K_v (n × n) [1/s]
    p21: ca.SX  # P₂₁ (n × n), the lower-left block of the Lyapunov matrix P
    p22: ca.SX  # P₂₂ (n × n), its lower-right block
    r: ca.SX  # the control weight r (1 × 1)


@dataclass(frozen=True)
class DesignPort:
    """One field of the design, as a port of every law's function."""

    name: str
    square: bool  # n × n (otherwise a scalar)
    unit: str
    doc: str


DESIGN_PORTS = (
    DesignPort("kp", True, "1/s^2", "position gain K_p of eq. (7), symmetric positive definite"),
    DesignPort("kv", True, "1/s", "velocity gain K_v of eq. (7), symmetric positive definite"),
    DesignPort("p21", True, "-", "block P21 (lower left) of the Lyapunov matrix P of P A + A^T P = -Q"),
    DesignPort("p22", True, "-", "block P22 (lower right) of the Lyapunov matrix P"),
    DesignPort("r", False, "-", "control weight r of u = (1/r) M(q)^-1 (P21 e + P22 ed), > 0"),
)
assert tuple(p.name for p in DESIGN_PORTS) == facts.DESIGN_PORTS, "design/facts.toml lists the design's ports"


def gain_symbols(n: int) -> Gains:
    """The design's symbols for an arm of n joints."""
    sym = {p.name: ca.SX.sym(p.name, n, n) if p.square else ca.SX.sym(p.name, 1, 1) for p in DESIGN_PORTS}
    return Gains(**sym)


def computed_torque(d: Derivation, s: Signals, g: Gains) -> ca.SX:
    """Eq. (7): τ = M(q) (q̈_ref + K_v ė + K_p e) + C(q, q̇) q̇ + G(q), e = q_ref − q."""
    commanded = s.qdd_ref + ca.mtimes(g.kv, s.errd) + ca.mtimes(g.kp, s.err)
    return d.inverse_dynamics(commanded)


@dataclass(frozen=True)
class Law:
    """One generated controller function."""

    name: str
    doc: str
    inputs: tuple[Signal, ...]
    output: Signal
    torque: Callable[[Derivation, Signals, Gains], ca.SX]
    benchmarked: bool  # timed against CasADi's C by the benchmarks, and listed in the op table


LAWS: tuple[Law, ...] = (
    Law(
        "computed_torque",
        "Computed-torque tracking law, eq. (7): τ = M(q)(q̈_ref + K_v ė + K_p e) + C(q, q̇) q̇ + G(q), e = q_ref − q.",
        (Q, QD, Q_REF, QD_REF, QDD_REF),
        TAU,
        computed_torque,
        benchmarked=True,
    ),
    Law(
        "hinf_auxiliary",
        "Global H∞ auxiliary input, eq. (8): u = (1/r) M(q)⁻¹ (P₂₁ e + P₂₂ ė).",
        (Q, E, ED),
        U,
        lambda d, s, g: hinf_auxiliary(d.mass_matrix, s.e, s.ed, g.p21, g.p22, g.r),
        benchmarked=False,
    ),
    Law(
        "hinf_torque",
        "Global H∞ tracking law, eq. (9): τ = computed_torque(...) + u, u from eq. (8).",
        (Q, QD, Q_REF, QD_REF, QDD_REF),
        TAU,
        lambda d, s, g: computed_torque(d, s, g) + hinf_auxiliary(d.mass_matrix, s.err, s.errd, g.p21, g.p22, g.r),
        benchmarked=True,
    ),
)
