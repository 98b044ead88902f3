"""Rigid-body dynamics of a planar n-link revolute arm, derived from its energies with CasADi SX.

Nothing here is hand-typed: the link geometry gives the centre-of-mass positions, those give the
kinetic energy T(q, q̇) and the potential energy V(q), and

    M(q)      = ∂²T/∂q̇²
    C(q, q̇)  from the Christoffel symbols of M, so that Ṁ − 2C is skew-symmetric
    G(q)      = ∂V/∂q

The physical parameters may be numbers (folded into the graph as constants) or SX symbols (the
"parametric" variant whose parameters are a runtime argument).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import casadi as ca

Scalar = float | ca.SX


@dataclass
class Params:
    """Physical parameters, one entry per link; numbers or SX symbols."""

    mass: Sequence[Scalar]  # [kg]
    length: Sequence[Scalar]  # [m]
    com: Sequence[Scalar]  # [m]
    inertia: Sequence[Scalar]  # [kg m^2]
    gravity: float  # [m/s^2]


def _direction(s: ca.SX, c: ca.SX, reference: str) -> tuple[ca.SX, ca.SX]:
    """Unit vector (horizontal, upward) along a link whose absolute angle has sine s, cosine c."""
    if reference == "up":
        return s, c
    if reference == "down":
        return s, -c
    if reference == "horizontal":
        return c, s
    raise ValueError(f"unknown reference direction {reference!r}")


def angle_offset(reference: str) -> float:
    """The φ with which a link at absolute angle θ points upward by cos(θ + φ) (see `_direction`)."""
    offsets = {"up": 0.0, "down": math.pi, "horizontal": -math.pi / 2}
    if reference not in offsets:
        raise ValueError(f"unknown reference direction {reference!r}")
    return offsets[reference]


def absolute_angles(q: ca.SX, angles: str) -> list[ca.SX]:
    """Absolute link angles θ from the generalised coordinates q."""
    n = q.shape[0]
    if angles == "absolute":
        return [q[i] for i in range(n)]
    thetas: list[ca.SX] = []
    acc = q[0]
    for i in range(n):
        acc = q[i] if i == 0 else acc + q[i]
        thetas.append(acc)
    return thetas


def _is_zero(x: Scalar) -> bool:
    return isinstance(x, (int, float)) and x == 0.0


@dataclass
class Energies:
    kinetic: ca.SX  # T(q, q̇) [J]
    potential: ca.SX  # V(q) [J]


def energies_geometric(q: ca.SX, qd: ca.SX, p: Params, angles: str, reference: str) -> Energies:
    """Kinetic and potential energy straight from the centre-of-mass positions: T = Σ ½ mᵢ |J_i(q) q̇|²
    + ½ Iᵢ θ̇ᵢ². This is the definition; [`energies`] is the same energy in a cheaper form, and a
    test checks that the two agree."""
    n = q.shape[0]
    thetas = absolute_angles(q, angles)
    jx: Scalar = 0.0  # the joint of link i sits at the sum of the full vectors of links 0..i-1
    jy: Scalar = 0.0
    kinetic: Scalar = 0.0
    potential: Scalar = 0.0
    for i in range(n):
        ux, uy = _direction(ca.sin(thetas[i]), ca.cos(thetas[i]), reference)
        cx, cy = jx + p.com[i] * ux, jy + p.com[i] * uy
        v = ca.jtimes(ca.vertcat(cx, cy), q, qd)  # centre-of-mass velocity = J(q) q̇
        kinetic = kinetic + 0.5 * p.mass[i] * ca.dot(v, v)
        if not _is_zero(p.inertia[i]):
            omega = ca.jtimes(thetas[i], q, qd)
            kinetic = kinetic + 0.5 * p.inertia[i] * omega * omega
        if p.gravity != 0.0:
            potential = potential + p.mass[i] * p.gravity * cy
        jx, jy = jx + p.length[i] * ux, jy + p.length[i] * uy
    return Energies(kinetic=ca.SX(kinetic), potential=ca.SX(potential))


def energies(q: ca.SX, qd: ca.SX, p: Params, angles: str, reference: str) -> Energies:
    """The arm's energies, written so that their derivatives stay small.

    The centre of mass of link i moves with ṗᵢ = Σ_{j≤i} d_ij θ̇_j u'(θ_j), d_ij = l_j (j < i) or
    c_i (j = i), where u'(θ) is the unit vector perpendicular to link direction u(θ). For every
    reference direction u'(θ_j)·u'(θ_k) = cos(θ_j − θ_k) = c_j c_k + s_j s_k (the angle-difference
    identity), so

        T = ½ Σ_j Σ_k a_jk (c_j c_k + s_j s_k) θ̇_j θ̇_k + ½ Σ_i I_i θ̇_i²,  a_jk = Σ_{i ≥ max(j,k)} m_i d_ij d_ik

    with cos 0 = 1 exactly on the diagonal: no sin² + cos² is left for the graph to carry, and
    only the n sines and cosines of the absolute angles appear.
    """
    n = q.shape[0]
    thetas = absolute_angles(q, angles)
    omegas = absolute_angles(qd, angles)  # θ̇ is linear in q̇ the same way θ is in q
    s = [ca.sin(t) for t in thetas]
    c = [ca.cos(t) for t in thetas]

    def d(i: int, j: int) -> Scalar:
        return p.length[j] if j < i else p.com[i]

    kinetic: Scalar = 0.0
    for j in range(n):
        for k in range(j, n):
            a: Scalar = 0.0
            for i in range(k, n):
                a = a + p.mass[i] * d(i, j) * d(i, k)
            if j == k:
                kinetic = kinetic + 0.5 * a * omegas[j] * omegas[j]
            else:  # the (j, k) and (k, j) terms together
                kinetic = kinetic + a * (c[j] * c[k] + s[j] * s[k]) * omegas[j] * omegas[k]
    for i in range(n):
        if not _is_zero(p.inertia[i]):
            kinetic = kinetic + 0.5 * p.inertia[i] * omegas[i] * omegas[i]
    # V = g Σ_i m_i y_i, y_i = Σ_{j<i} l_j u_y(θ_j) + c_i u_y(θ_i): collect per link direction.
    potential: Scalar = 0.0
    if p.gravity != 0.0:
        for j in range(n):
            _, uy = _direction(s[j], c[j], reference)
            weight: Scalar = p.mass[j] * p.com[j]
            for i in range(j + 1, n):
                weight = weight + p.mass[i] * p.length[j]
            potential = potential + p.gravity * weight * uy
    return Energies(kinetic=ca.SX(kinetic), potential=ca.SX(potential))


@dataclass
class Dynamics:
    """Symbolic M(q), C(q, q̇) and G(q) with the symbols they are expressed in."""

    q: ca.SX
    qd: ca.SX
    mass_matrix: ca.SX  # (n, n) [kg m^2]
    coriolis_matrix: ca.SX  # (n, n) [kg m^2/s]
    coriolis_vector: ca.SX  # (n, 1) [N m], C(q, q̇) q̇
    gravity: ca.SX  # (n, 1) [N m]
    energies: Energies


def derive(q: ca.SX, qd: ca.SX, p: Params, angles: str, reference: str) -> Dynamics:
    """M, C, G of the arm from its energies."""
    n = q.shape[0]
    e = energies(q, qd, p, angles, reference)
    mass, _ = ca.hessian(e.kinetic, qd)
    mass = ca.simplify(mass)
    # T is quadratic in q̇, so its Hessian does not depend on q̇; check it rather than trust it.
    if ca.depends_on(mass, qd):
        raise AssertionError("derived M(q) depends on q̇: the kinetic energy is not quadratic in q̇")
    # dm[i] = ∂M/∂q_i
    dm = [ca.jacobian(ca.vec(mass), q[i]).reshape((n, n)) for i in range(n)]
    # C_kj = Σ_i Γ_kji q̇_i, with Γ_kji = ½ (∂M_kj/∂q_i + ∂M_ki/∂q_j − ∂M_ij/∂q_k)
    cor = ca.SX.zeros(n, n)
    for k in range(n):
        for j in range(n):
            acc: Scalar = 0.0
            for i in range(n):
                gamma = 0.5 * (dm[i][k, j] + dm[j][k, i] - dm[k][i, j])
                acc = acc + gamma * qd[i]
            cor[k, j] = acc
    # C q̇ without the n³ Christoffel sum, from Lagrange's equation d/dt ∂T/∂q̇ − ∂T/∂q:
    # C(q, q̇) q̇ = Ṁ q̇ − ∂T/∂q, with Ṁ q̇ = (∂(M q̇)/∂q) q̇. Equal to the Christoffel C times q̇
    # (tested), at O(n²) cost.
    cqd = ca.jtimes(ca.mtimes(mass, qd), q, qd) - ca.gradient(e.kinetic, q)
    grav = ca.densify(ca.gradient(e.potential, q))
    return Dynamics(
        q=q, qd=qd, mass_matrix=mass, coriolis_matrix=cor, coriolis_vector=ca.densify(cqd), gravity=grav, energies=e
    )


def ldlt_solve(m: ca.SX, b: ca.SX) -> ca.SX:
    """x = M⁻¹ b by an LDLᵀ factorisation unrolled into the graph (M symmetric positive definite).

    No inverse is formed and no runtime linear algebra is needed: the graph holds one reciprocal
    per pivot (the IR keeps it so: design/ssa.py), O(n³) multiply-adds for the factorisation and
    O(n²) for the two triangular solves.
    """
    n = m.shape[0]
    zero = ca.SX(0.0)
    low = [[zero] * n for _ in range(n)]
    # L_ij D_j, kept from before the division: L_ik L_jk D_k = (L_ik D_k) L_jk is one product
    scaled = [[zero] * n for _ in range(n)]
    dinv = [zero] * n
    for j in range(n):
        dj = m[j, j]
        for k in range(j):
            dj = dj - scaled[j][k] * low[j][k]
        dinv[j] = 1.0 / dj
        for i in range(j + 1, n):
            lij = m[i, j]
            for k in range(j):
                lij = lij - scaled[i][k] * low[j][k]
            scaled[i][j] = lij
            low[i][j] = lij * dinv[j]
    y = [zero] * n
    for i in range(n):  # L y = b
        yi = b[i]
        for k in range(i):
            yi = yi - low[i][k] * y[k]
        y[i] = yi
    x = [zero] * n
    for i in reversed(range(n)):  # D Lᵀ x = y
        xi = y[i] * dinv[i]
        for k in range(i + 1, n):
            xi = xi - low[k][i] * x[k]
        x[i] = xi
    out: ca.SX = ca.vertcat(*x)
    return out
