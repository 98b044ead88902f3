"""The error system, its Lyapunov matrix P, and the tracking controllers (paper eqs. 7–9).

See ../shared/design/hinf.md for the mathematics.
"""

from __future__ import annotations

import casadi as ca
import numpy as np
import scipy.linalg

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


def computed_torque(
    m: ca.SX, cqd: ca.SX, g: ca.SX, e: ca.SX, ed: ca.SX, qdd_ref: ca.SX, kp: np.ndarray, kv: np.ndarray
) -> ca.SX:
    """Eq. (7): τ = M (q̈_ref + K_v ė + K_p e) + C q̇ + G."""
    return ca.mtimes(m, qdd_ref + ca.mtimes(ca.DM(kv), ed) + ca.mtimes(ca.DM(kp), e)) + cqd + g


def hinf_auxiliary(m: ca.SX, e: ca.SX, ed: ca.SX, p: np.ndarray, r: float) -> ca.SX:
    """Eq. (8) with the weight r of hinf.md: u = (1/r) M⁻¹ (P₂₁ e + P₂₂ ė), by an unrolled LDLᵀ solve."""
    n = m.shape[0]
    p21, p22 = ca.DM(p[n:, :n]), ca.DM(p[n:, n:])
    rhs = (ca.mtimes(p21, e) + ca.mtimes(p22, ed)) / r
    return ldlt_solve(m, rhs)
