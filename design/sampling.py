"""What the designed loop needs to run: its fastest closed-loop rate, the longest zero-order-hold
control period for which it stays stable, and the integrator step a simulation of it needs.

The error system with the H∞ law (9), linearised at rest at a configuration q, is

    ë = −(K_p + (1/r) M⁻² P₂₁) e − (K_v + (1/r) M⁻² P₂₂) ė,

so A_cl(q) = [[0, I], [−K_p − (1/r) M⁻² P₂₁, −K_v − (1/r) M⁻² P₂₂]]. Sampled with a zero-order
hold of period T, the command (which cancels G at the sample) is held while gravity changes with
q, so between samples ë = v_k − M⁻¹ G_q (e − e_k) with v_k = −K(q) x_k: x_{k+1} = Φ(T) x_k with
Φ from the exact discretisation of that affine system. The period is stable when ρ(Φ) < 1; T* is
the smallest, over the configurations sampled, of the largest stable period (found by bisection
below the first unstable one).
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np
import scipy.linalg

from .hinf import Limits, ranges

# RK4 is stable on the negative real axis for |λ| h < 2.785; for complex λ of the lightly
# damped modes the boundary is closer, so the recommendation keeps a margin.
RK4_STABLE_LH = 2.5
CONFIGURATIONS = 400
PERIOD_CANDIDATES = 24
SEED = 20261214
MAX_HALVINGS = 100  # below the first period tried, before no stable period is reported (0)


@dataclass(frozen=True)
class Sampling:
    fastest_rate: float  # [1/s] max over q of the largest |eigenvalue| of A_cl(q)
    fastest_at: list[float]  # [rad] where it is attained
    max_period: float  # [s] T*: the longest stable zero-order-hold control period
    max_period_at: list[float]  # [rad] the configuration that limits it
    rk4_step: float  # [s] the largest RK4 step that keeps the fastest mode stable


def _gains(minv: np.ndarray, kp: np.ndarray, kv: np.ndarray, p: np.ndarray, r: float) -> np.ndarray:
    """K(q) with ë = −K(q) x: [K_p + (1/r) M⁻² P₂₁, K_v + (1/r) M⁻² P₂₂] (n × 2n)."""
    n = kp.shape[0]
    m2 = minv @ minv
    return np.hstack([kp + m2 @ p[n:, :n] / r, kv + m2 @ p[n:, n:] / r])


def _phi(k: np.ndarray, stiffness: np.ndarray, period: float) -> np.ndarray:
    """Φ of x = [e; ė] over one held period; `stiffness` = M⁻¹ ∂G/∂q."""
    n = k.shape[0]
    eye, zero = np.eye(n), np.zeros((n, n))
    a0 = np.block([[zero, eye], [-stiffness, zero]])
    # Held input v_k = −K x_k + M⁻¹ G_q e_k enters ë; exact discretisation via one matrix exponential.
    b = np.vstack([zero, eye])
    aug = np.zeros((4 * n, 4 * n))
    aug[: 2 * n, : 2 * n] = a0
    aug[: 2 * n, 2 * n :] = b @ np.hstack([eye, zero])
    e = scipy.linalg.expm(aug * period)
    ad, bd = e[: 2 * n, : 2 * n], e[: 2 * n, 2 * n :]
    held = np.vstack([-k + np.hstack([stiffness, zero]), np.zeros((n, 2 * n))])
    out: np.ndarray = ad + bd @ held
    return out


def _stable(k: np.ndarray, stiffness: np.ndarray, period: float) -> bool:
    return bool(np.max(np.abs(np.linalg.eigvals(_phi(k, stiffness, period)))) < 1.0)


def _max_period(k: np.ndarray, stiffness: np.ndarray, upper: float) -> float:
    """The largest T ≤ `upper` below which the periods tried are stable (bisection, relative 1e-6)."""
    lo, hi = 0.0, upper
    # March up in factors of 1.25 from a surely stable period (1/1000 of `upper`, i.e. 1/100 of
    # the fastest mode's time constant) to the first unstable one.
    t = upper * 1e-3
    while t < upper and _stable(k, stiffness, t):
        lo, t = t, t * 1.25
    hi = min(t, upper)
    if lo == 0.0:
        # Unstable already there (held gravity stiffer than the loop): halve down to a stable one.
        t = upper * 1e-3
        for _ in range(MAX_HALVINGS):
            t *= 0.5
            if _stable(k, stiffness, t):
                lo, hi = t, 2.0 * t
                break
        else:
            return 0.0
    while hi - lo > 1e-6 * hi:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if _stable(k, stiffness, mid) else (lo, mid)
    return lo


def analyse(
    mass_matrix: ca.Function,
    gravity: ca.Function,
    kp: np.ndarray,
    kv: np.ndarray,
    p: np.ndarray,
    r: float,
    extra: list[list[float]],
    limits: Limits | None = None,
) -> Sampling:
    """The rates and periods over seeded random configurations within `limits` (per joint; None:
    the full turn) plus `extra` (e.g. β*'s maximiser)."""
    n = kp.shape[0]
    rng = np.random.default_rng(SEED + n)
    lo, hi = ranges(limits or [None] * n)
    qs = np.vstack([rng.uniform(lo, hi, (CONFIGURATIONS, n)), np.atleast_2d(np.array(extra, dtype=float))])
    q_sym = ca.SX.sym("q", n)
    dg = ca.Function("dg", [q_sym], [ca.jacobian(gravity(q_sym), q_sym)])
    ms = np.array(mass_matrix.map(qs.shape[0])(qs.T)).reshape(n, qs.shape[0], n).transpose(1, 0, 2)
    with np.errstate(all="ignore"):
        minvs = np.linalg.inv(ms) if np.all(np.isfinite(ms)) else ms
    if not (np.all(np.isfinite(minvs)) and np.all(np.isfinite(p))):
        raise FloatingPointError("M(q)⁻¹ or P is not finite at the sampled configurations")
    gains = [_gains(minv, kp, kv, p, r) for minv in minvs]
    rates = np.array(
        [np.max(np.abs(np.linalg.eigvals(np.block([[np.zeros((n, n)), np.eye(n)], [-k]])))) for k in gains]
    )
    # The period is limited where the loop is fastest: bisect at the fastest configurations
    # and at the ones given (β*'s maximiser).
    candidates = sorted(
        set(np.argsort(-rates, kind="stable")[:PERIOD_CANDIDATES]) | set(range(CONFIGURATIONS, len(qs)))
    )
    worst_period, period_at = np.inf, qs[candidates[0]]
    for i in candidates:
        stiffness = minvs[i] @ np.array(dg(qs[i]))
        # No stable period can exceed a few times the fastest mode's time constant.
        period = _max_period(gains[i], stiffness, upper=10.0 / max(float(rates[i]), 1e-9))
        if period < worst_period:
            worst_period, period_at = period, qs[i]
    best = int(np.argmax(rates))
    best_rate, rate_at = float(rates[best]), qs[best]
    return Sampling(
        fastest_rate=best_rate,
        fastest_at=[float(x) for x in rate_at],
        max_period=float(worst_period),
        max_period_at=[float(x) for x in period_at],
        rk4_step=RK4_STABLE_LH / best_rate,
    )


# M(q) whose condition number exceeds this leaves fewer than four significant digits to the
# controller's terms M(q) (K_p e + K_v ė + u): the derivation treats it as singular.
MAX_CONDITION = 1e12
CONDITION_CONFIGURATIONS = 64


@dataclass(frozen=True)
class Conditioning:
    condition: float  # the largest condition number of M(q) over the configurations sampled (inf: singular)
    at: list[float]  # [rad or m] where
    joint: int  # the joint that dominates M's eigenvector of the smallest eigenvalue there


def conditioning(mass_matrix: ca.Function, n: int, limits: Limits | None = None) -> Conditioning:
    """The worst conditioning of M(q) over seeded configurations within `limits`."""
    rng = np.random.default_rng(SEED + 7 * n)
    lo, hi = ranges(limits or [None] * n)
    qs = np.vstack([np.zeros((1, n)), rng.uniform(lo, hi, (CONDITION_CONFIGURATIONS, n))])
    ms = np.array(mass_matrix.map(qs.shape[0])(qs.T)).reshape(n, qs.shape[0], n).transpose(1, 0, 2)
    worst = Conditioning(condition=0.0, at=[0.0] * n, joint=0)
    with np.errstate(all="ignore"):
        for q, m in zip(qs, ms, strict=True):
            if not np.all(np.isfinite(m)):
                return Conditioning(
                    condition=np.inf, at=[float(x) for x in q], joint=int(np.argmax(~np.isfinite(m).all(1)))
                )
            lam, vec = np.linalg.eigh(0.5 * (m + m.T))
            cond = np.inf if lam[0] <= 0.0 else float(lam[-1] / lam[0])
            if cond > worst.condition:
                worst = Conditioning(condition=cond, at=[float(x) for x in q], joint=int(np.argmax(np.abs(vec[:, 0]))))
    return worst
