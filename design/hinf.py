"""The global H∞ certificate (derived in docs/hinf.md), and the two inverse design modes.

    β* = sup_q λ_max(R P₂ᵀ M(q)⁻² P₂ R),  R = (Q − WᵀW)^(−1/2),  P₂ = [P₂₁ P₂₂]
    γ*  = (1/r + 1/β*)^(−1/2)     (H∞ law, eq. 9)
    γ_ctc* = √β*                  (computed torque alone, u = 0)

λ_max(R P₂ᵀ M⁻² P₂ R) = ‖M⁻¹ P₂ R‖₂², the squared largest singular value. M of a planar arm
depends only on angle differences (absolute angles) or on q₂…q_n (relative angles), so the
supremum is over the torus of the n − 1 angles q₂…q_n with q₁ = 0. For n ≤ 3 a dense grid is
refined locally; for larger n, seeded multistart IPOPT maximises ‖M(q)⁻¹ P₂ R v‖² over q and
the unit vector v, a smooth problem whose maximum is the same β*.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import casadi as ca
import numpy as np
import scipy.optimize

from . import control, guard, progress
from .model import ldlt_solve

DEFAULT_GRID = {1: 1, 2: 3600, 3: 360}
DEFAULT_STARTS = 24
REFINE_TOP = 8


class DesignError(ValueError):
    """An infeasible or invalid H∞ design request; the message names the file and the fields."""


@dataclass(frozen=True)
class HinfSettings:
    mode: str = "fixed_r"  # "fixed_r" | "target_gamma" | "optimal_q_scale"
    target_gamma: float | None = None  # [rad, rad/s per N m] for "target_gamma"
    r_min: float = 1e-12  # smallest r the designer accepts (actuator authority), "target_gamma"
    q_scale_min: float = 1.0  # bounds of s in Q = s Q₀, "optimal_q_scale"
    q_scale_max: float = 1.0
    grid: int | None = None  # points per free angle, n <= 3 (default by n)
    starts: int = DEFAULT_STARTS  # IPOPT starts, n > 3
    seed: int = 1
    control_period: float | None = None  # [s] the digital controller's period the design must allow


@dataclass
class Certificate:
    beta_star: float
    gamma_star: float
    gamma_ctc_star: float
    r: float
    q_scale: float
    method: str
    resolution: int | None  # grid points per free angle
    starts: int | None
    maximiser: list[float]  # q at which β* is attained [rad]
    notes: list[str] = field(default_factory=list)


def inv_sqrt_spd(a: np.ndarray) -> np.ndarray:
    lam, v = np.linalg.eigh(0.5 * (a + a.T))
    out: np.ndarray = (v / np.sqrt(lam)) @ v.T
    return out


def wrap(angle: float) -> float:
    """The angle in [−π, π), with −0.0 and round-off near 0 normalised."""
    a = float(np.mod(angle + np.pi, 2.0 * np.pi) - np.pi)
    return 0.0 if abs(a) < 1e-6 else a


def gamma_star(r: float, beta: float) -> float:
    return float((1.0 / r + 1.0 / beta) ** -0.5)


Limits = list[tuple[float, float] | None]  # per joint: its position range, or None (the full turn)


def ranges(limits: Limits) -> tuple[np.ndarray, np.ndarray]:
    """The lower and upper bound of each coordinate: a joint's position limits, or [−π, π]."""
    lower = np.array([-np.pi if lim is None else lim[0] for lim in limits])
    upper = np.array([np.pi if lim is None else lim[1] for lim in limits])
    return lower, upper


class BetaProblem:
    """β(q) for one arm, vectorised over configurations."""

    def __init__(self, mass_matrix: ca.Function, n: int, limits: Limits | None = None):
        self.n = n
        self.mass_matrix = mass_matrix
        # The range of each free coordinate q₂…qₙ: a joint's position limits, or the full turn.
        free = (limits or [None] * n)[1:]
        self.periodic = [lim is None for lim in free]
        self.lower, self.upper = ranges(free)

    def clip(self, free: np.ndarray) -> np.ndarray:
        """Free coordinates held inside the joint limits (periodic ones are left alone)."""
        out: np.ndarray = np.where(self.periodic, free, np.clip(free, self.lower, self.upper))
        return out

    def uniform(self, rng: np.random.Generator, k: int) -> np.ndarray:
        """k random free-coordinate vectors within the ranges."""
        out: np.ndarray = rng.uniform(self.lower, self.upper, (k, self.n - 1))
        return out

    @property
    def bounded(self) -> bool:
        return not all(self.periodic)

    def free_to_q(self, free: np.ndarray) -> np.ndarray:
        """(k, n−1) free angles -> (k, n) configurations with q₁ = 0."""
        free = np.atleast_2d(free)
        return np.hstack([np.zeros((free.shape[0], 1)), free])

    def inverse_masses(self, qs: np.ndarray) -> np.ndarray:
        """(k, n) configurations -> (k, n, n) M(q)⁻¹."""
        k = qs.shape[0]
        out = np.array(self.mass_matrix.map(k)(qs.T))  # n x (n k), blocks side by side
        ms = out.reshape(self.n, k, self.n).transpose(1, 0, 2)
        return np.linalg.inv(ms)

    @staticmethod
    def betas(minv: np.ndarray, b: np.ndarray) -> np.ndarray:
        """‖M⁻¹ B‖₂² for each configuration, B = P₂ R."""
        out: np.ndarray = np.linalg.norm(minv @ b, ord=2, axis=(1, 2)) ** 2
        return out

    def beta_at(self, q: np.ndarray, b: np.ndarray) -> float:
        return float(self.betas(self.inverse_masses(np.atleast_2d(q)), b)[0])


def beta_matrix(p: np.ndarray, q: np.ndarray, w: np.ndarray) -> np.ndarray:
    """B = P₂ R with R = (Q − WᵀW)^(−1/2)."""
    n = p.shape[0] // 2
    out: np.ndarray = p[n:, :] @ inv_sqrt_spd(q - w.T @ w)
    return out


def _grid(problem: BetaProblem, resolution: int) -> np.ndarray:
    """A grid over the free coordinates: the full turn without its end point, or a joint's range with both."""
    axes = [
        -np.pi + 2.0 * np.pi * np.arange(resolution) / resolution if per else np.linspace(lo, hi, resolution)
        for per, lo, hi in zip(problem.periodic, problem.lower, problem.upper, strict=True)
    ]
    mesh = np.meshgrid(*axes, indexing="ij")
    return np.stack([m.ravel() for m in mesh], axis=1)


def beta_grid(problem: BetaProblem, b: np.ndarray, resolution: int) -> tuple[float, np.ndarray, list[float]]:
    """Dense grid over the free angles, then Nelder–Mead from the best grid points."""
    free = _grid(problem, resolution)
    vals = problem.betas(problem.inverse_masses(problem.free_to_q(free)), b)
    order = np.argsort(-vals, kind="stable")[:REFINE_TOP]
    best, best_free = float(vals[order[0]]), free[order[0]]
    step = 2.0 * np.pi / resolution
    for k, i in enumerate(order):
        progress.step("β* grid refinement", k, len(order), best)
        res = scipy.optimize.minimize(
            lambda f: -problem.beta_at(problem.free_to_q(problem.clip(f))[0], b),
            free[i],
            method="Nelder-Mead",
            options={
                "xatol": 1e-10,
                "fatol": 1e-16 * best,
                "initial_simplex": free[i] + step * np.vstack([np.zeros(problem.n - 1), np.eye(problem.n - 1)]),
            },
        )
        if -res.fun > best:
            best, best_free = float(-res.fun), problem.clip(res.x)
    return best, problem.free_to_q(best_free)[0], [float(v) for v in vals[order]]


def beta_multistart(problem: BetaProblem, b: np.ndarray, starts: int, seed: int) -> tuple[float, np.ndarray]:
    """Seeded multistart IPOPT on max ‖M(q)⁻¹ B v‖² s.t. |v| = 1, over the free angles and v."""
    n = problem.n
    free = ca.SX.sym("free", n - 1)
    v = ca.SX.sym("v", 2 * n)
    q = ca.vertcat(0, free)
    m = problem.mass_matrix(q)
    x = ldlt_solve(m, ca.mtimes(ca.DM(b), v))
    nlp = {"x": ca.vertcat(free, v), "f": -ca.dot(x, x), "g": ca.dot(v, v) - 1}
    solver = ca.nlpsol(
        "beta",
        "ipopt",
        nlp,
        {"ipopt.print_level": 0, "print_time": 0, "ipopt.sb": "yes", "ipopt.max_iter": 500, "ipopt.tol": 1e-12},
    )
    rng = np.random.default_rng(seed)
    best, best_q = -np.inf, np.zeros(n)
    lbx = np.concatenate([np.where(problem.periodic, -np.inf, problem.lower), np.full(2 * n, -np.inf)])
    ubx = np.concatenate([np.where(problem.periodic, np.inf, problem.upper), np.full(2 * n, np.inf)])
    for k in range(starts):
        progress.step("β* multistart, start", k, starts, best if k else None)
        f0 = problem.uniform(rng, 1)[0] if problem.bounded else rng.uniform(-np.pi, np.pi, n - 1)
        v0 = rng.normal(size=2 * n)
        sol = solver(x0=np.concatenate([f0, v0 / np.linalg.norm(v0)]), lbg=0, ubg=0, lbx=lbx, ubx=ubx)
        guard.check()  # CasADi ends a solve quietly on Ctrl-C; the signal is recorded
        fq = problem.free_to_q(np.array(sol["x"]).ravel()[: n - 1])[0]
        val = problem.beta_at(fq, b)  # the exact λ_max at the point found
        if val > best:
            best, best_q = val, fq
    # A seeded random sample guards the multistart: β* is at least the largest sample.
    sample = problem.free_to_q(problem.uniform(rng, 4000))
    vals = problem.betas(problem.inverse_masses(sample), b)
    i = int(np.argmax(vals))
    if vals[i] > best:
        best, best_q = float(vals[i]), sample[i]
    return float(best), best_q


def sup_beta(
    problem: BetaProblem, b: np.ndarray, s: HinfSettings
) -> tuple[float, np.ndarray, str, int | None, int | None]:
    """(β*, maximiser, method, grid resolution or None, starts or None)."""
    n = problem.n
    if n == 1:
        q = np.zeros(1)
        return problem.beta_at(q, b), q, "constant (M does not depend on q for n = 1)", None, None
    if n <= 3:
        res = s.grid or DEFAULT_GRID[n]
        beta, q, _ = beta_grid(problem, b, res)
        return beta, q, "dense grid over the free angles, then Nelder-Mead refinement", res, None
    beta, q = beta_multistart(problem, b, s.starts, s.seed)
    return beta, q, "seeded multistart IPOPT (with a 4000-point random sample as a floor)", None, s.starts


def smallest_stable_r(
    period_of: Callable[[float], float], period: float, r0: float, halvings: int = 40
) -> float | None:
    """The smallest r (the stable end of a bisection in log r, `halvings` halvings of a decade)
    whose sampled loop is stable at `period`, searching from r0; the loop slows down as r grows.
    None if even 1e12 r0 is too fast (computed torque alone is)."""
    if period_of(r0) >= period:
        lo, hi = r0 / 10.0, r0
        while period_of(lo) >= period:
            lo, hi = lo / 10.0, lo
            if lo < 1e-12 * r0:
                return hi
    else:
        lo, hi = r0, r0 * 10.0
        while period_of(hi) < period:
            lo, hi = hi, hi * 10.0
            if hi > 1e12 * r0:
                return None
    for k in range(halvings):
        progress.step("smallest stable r, bisection", k, halvings, hi)
        mid = float(np.sqrt(lo * hi))
        lo, hi = (lo, mid) if period_of(mid) >= period else (mid, hi)
    return hi


# max_period(P, r, extra): the longest stable zero-order-hold period of the loop with P and r,
# over the sampled configurations and `extra` (design/sampling.py, given by functions.build).
PeriodOf = Callable[[np.ndarray, float, list[list[float]]], float]


def design(
    source: str,
    settings: HinfSettings,
    *,
    mass_matrix: ca.Function,
    n: int,
    kp: np.ndarray,
    kv: np.ndarray,
    q0: np.ndarray,
    w: np.ndarray,
    r_file: float,
    r_given: bool,
    limits: Limits | None = None,
    max_period: PeriodOf | None = None,
) -> tuple[Certificate, np.ndarray, np.ndarray]:
    """Run the chosen mode. Returns the certificate, the (possibly scaled) Q and its P. β* is a
    supremum over q₂…qₙ within `limits` (per joint; None: the full turn). With
    `settings.control_period` and `max_period`, the Q-scale search keeps to the scales whose
    sampled loop is stable at that period."""
    problem = BetaProblem(mass_matrix, n, limits)
    a = control.error_system(kp, kv)
    notes: list[str] = []
    scale = 1.0
    if settings.mode == "optimal_q_scale":
        lo, hi = settings.q_scale_min, settings.q_scale_max
        lam = float(np.linalg.eigvalsh(lo * q0 - w.T @ w).min())
        if lam <= 0:
            raise DesignError(
                f"{source}: hinf.q_scale_min, controller.q, controller.w: q_scale_min * Q - W^T W "
                f"must be positive definite; smallest eigenvalue is {lam:.6g}"
            )
        p0 = control.solve_lyapunov(a, q0)  # P is linear in Q: P(s Q₀) = s P(Q₀)
        if n <= 3:
            free = _grid(problem, min(settings.grid or DEFAULT_GRID[n], 720)) if n > 1 else np.zeros((1, 0))
        else:
            free = problem.uniform(np.random.default_rng(settings.seed), 4000)
        qs = problem.free_to_q(free)
        minv = problem.inverse_masses(qs)

        def beta_of(sc: float) -> float:
            return float(problem.betas(minv, beta_matrix(sc * p0, sc * q0, w)).max())

        def gamma_of(log_s: float) -> float:
            return gamma_star(r_file, beta_of(float(np.exp(log_s))))

        def best_scale(lo: float, hi: float, objective: Callable[[float], float]) -> float:
            if hi <= lo:
                return lo
            res = scipy.optimize.minimize_scalar(
                objective, bounds=(np.log(lo), np.log(hi)), method="bounded", options={"xatol": 1e-6}
            )
            return float(np.exp(res.x))

        period = settings.control_period
        if period is not None and max_period is not None:
            # K(q) = (1/r) M⁻² P₂ and P(s Q₀) = s P₀: the sampled loop at scale s is the loop of
            # P₀ at r/s, so the period allows the scales s <= r/ρ, ρ the smallest stable r of P₀.
            worst = [[float(x) for x in qs[int(np.argmax(problem.betas(minv, beta_matrix(p0, q0, w))))]]]

            def period_of(rho: float) -> float:
                return max_period(p0, rho, worst)

            rho = smallest_stable_r(period_of, period, r_file / lo, halvings=24)  # ρ to 1.4e-7 relative
            if rho is None:
                raise DesignError(
                    f"{source}: hinf.control_period: {period:.6g} s is too long even for computed torque alone "
                    "with these gains; lower controller.kp and controller.kv or sample faster"
                )
            cap = r_file / rho
            if cap < lo:
                # The best γ* at the period with r free: at each scale s the smallest r is s ρ.
                s_best = best_scale(lo, hi, lambda log_s: gamma_star(np.exp(log_s) * rho, beta_of(np.exp(log_s))))
                g_best = gamma_star(s_best * rho, beta_of(s_best))
                raise DesignError(
                    f"{source}: hinf.q_scale_min, hinf.q_scale_max, hinf.control_period: no Q scale in "
                    f"[{lo:.6g}, {hi:.6g}] gives a loop stable at {period:.6g} s with r = {r_file:.6g} (at "
                    f"q_scale_min it is stable only for control periods <= {period_of(r_file / lo):.6g} s; the "
                    f"period allows scales <= {cap:.6g}). The best achievable at {period:.6g} s is γ* = "
                    f"{g_best:.6g} (Q scale {s_best:.6g}, r = {s_best * rho:.6g}): raise controller.r or sample faster"
                )
            if cap < hi:
                notes.append(f"control_period = {period:g} s allows Q scales <= {cap:.6g}")
                hi = cap
        scale = best_scale(lo, hi, gamma_of)
        notes.append(f"Q scale chosen in [{lo:g}, {hi:g}] to minimise γ* at r = {r_file:g}: s = {scale:.6g}")
    q = scale * q0
    p = control.solve_lyapunov(a, q)
    b = beta_matrix(p, q, w)
    beta, qmax, method, resolution, starts = sup_beta(problem, b, settings)
    gamma_ctc = float(np.sqrt(beta))

    r = r_file
    if settings.mode == "target_gamma":
        target = settings.target_gamma
        if target is None:
            raise DesignError(f'{source}: hinf.target_gamma: required when mode = "target_gamma"')
        if target >= gamma_ctc:
            raise DesignError(
                f"{source}: hinf.target_gamma: {target:.6g} >= γ_ctc* = {gamma_ctc:.6g}: computed "
                "torque alone certifies it and the weakest auxiliary input is none (r -> infinity); "
                'ask for a smaller target or use mode = "fixed_r"'
            )
        # γ*² = 1 / (1/r + 1/β*) <= γ²  <=>  1/r >= 1/γ² − 1/β*
        r = 1.0 / (1.0 / target**2 - 1.0 / beta)
        if r < settings.r_min:
            best = gamma_star(settings.r_min, beta)
            raise DesignError(
                f"{source}: hinf.target_gamma: {target:.6g} is infeasible with r >= hinf.r_min = "
                f"{settings.r_min:.6g}; it needs r = {r:.6g}. The best achievable is γ* = {best:.6g}"
            )
        notes.append(f"r chosen as the largest that certifies γ = {target:g}: r = {r:.6g}")
    elif r_given is False and settings.mode == "fixed_r":
        notes.append("r = 1 (default): the paper's eq. (8) exactly")
    cert = Certificate(
        beta_star=beta,
        gamma_star=gamma_star(r, beta),
        gamma_ctc_star=gamma_ctc,
        r=r,
        q_scale=scale,
        method=method,
        resolution=resolution,
        starts=starts,
        maximiser=[wrap(x) for x in qmax],
        notes=notes,
    )
    return cert, q, p


def gain(minv: np.ndarray, p: np.ndarray, r: float) -> np.ndarray:
    """K(q) = (1/r) M(q)⁻¹ P₂: u = K(q) x."""
    n = minv.shape[0]
    out: np.ndarray = minv @ p[n:, :] / r
    return out
