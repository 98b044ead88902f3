"""The Newton–Euler equations of one body: the force and moment that move a link.

The recursive Newton–Euler pass (rnea.py) calls `link_force` once per link; `regrouped`
(regroup.py) uses `link_force_cost` to choose the cheaper grouping of a link's inertia.
"""

from __future__ import annotations

from collections.abc import Sequence

import casadi as ca

from .algebra import Inertia, Scalar, Vec, add, cross, is_zero, matvec, mul, scale, total


def link_force(b: Inertia, omega: Vec, alpha: Vec, acc: Vec) -> tuple[Vec, Vec, list[list[Scalar]]]:
    """The force and moment (about its origin) that move a link at ω, α with its origin
    accelerating at `acc`: f = m a + U h, n = A α + ω × (A ω) + h × a; and U (see `spin`)."""
    u = spin(omega, alpha)
    f = add(scale(b.mass, acc), matvec(u, b.first))
    io = b.rot
    if b.j_zero is not None:
        moment = turning_moment(u, omega, io, b.j_zero)
    elif products_pay(io):
        moment = add(matvec(io, alpha), gyroscopic(io, omega))
    else:
        moment = add(matvec(io, alpha), cross(omega, matvec(io, omega)))
    return f, add(moment, cross(b.first, acc)), u


def link_force_cost(b: Inertia) -> int:
    """The operations of `link_force` for general ω, α, a, U's included."""
    x = ca.SX.sym("x", 9)
    f, nn, _ = link_force(b, (x[0], x[1], x[2]), (x[3], x[4], x[5]), (x[6], x[7], x[8]))
    fn = ca.Function("link", [x], [ca.vertcat(*[ca.SX(v) for v in (*f, *nn)])], {"allow_free": True})
    skip = (ca.OP_INPUT, ca.OP_OUTPUT, ca.OP_CONST, ca.OP_ASSIGN)
    return sum(1 for k in range(fn.n_instructions()) if fn.instruction_id(k) not in skip)


def spin(omega: Vec, alpha: Vec) -> list[list[Scalar]]:
    """U = [α]× + [ω]×[ω]×, so that U x = α × x + ω × (ω × x): the acceleration of a point at x on
    a body turning at ω, α about the frame's origin. Its entries are the six products ω_r ω_c and
    α; one U serves both the link's force (U h) and its child's origin (U t)."""
    p = [[mul(omega[r], omega[c]) for c in range(3)] for r in range(3)]
    out: list[list[Scalar]] = [[0.0] * 3 for _ in range(3)]
    for r in range(3):
        s_, t = (r + 1) % 3, (r + 2) % 3
        out[r][r] = -total(p[s_][s_], p[t][t])
        out[r][s_] = total(p[min(r, s_)][max(r, s_)], -alpha[t])
        out[s_][r] = total(p[min(r, s_)][max(r, s_)], alpha[t])
    return out


def turning_moment(u: Sequence[Sequence[Scalar]], omega: Vec, a: Sequence[Sequence[Scalar]], j_zero: int) -> Vec:
    """A α + ω × (A ω) = ∫ r × (U r) dm, the moment about the origin that turning at U takes:
    with the pseudo-inertia J = ∫ r rᵀ dm = ½ tr(A) 1 − A, entry r is (U J)_ts − (U J)_st for
    (r, s, t) cyclic, which reuses U and skips J's zeros; J_kk of axis `j_zero` is zero by
    construction (`regrouped`) and is set so exactly."""
    tr = mul(0.5, total(a[0][0], a[1][1], a[2][2]))
    j = [[total(tr, -a[r][c]) if r == c else -a[r][c] for c in range(3)] for r in range(3)]
    j[j_zero][j_zero] = 0.0
    diag = [mul(omega[r], omega[r]) for r in range(3)]

    def uj(r: int, c: int) -> Scalar:
        # U's diagonal −(ω_s² + ω_t²) may be shifted by |ω|² to ω_r² (the product U has), since a
        # multiple of 1 adds only a symmetric c J, which (U J)_ts − (U J)_st cancels
        return total(*(mul(diag[r] if k == r else u[r][k], j[k][c]) for k in range(3)))

    out: list[Scalar] = [0.0, 0.0, 0.0]
    for r in range(3):
        s_, t = (r + 1) % 3, (r + 2) % 3
        out[r] = total(uj(t, s_), -uj(s_, t))
    return (out[0], out[1], out[2])


def products_pay(a: Sequence[Sequence[Scalar]]) -> bool:
    """Whether `gyroscopic` takes fewer operations than ω × (A ω) for this A (counting the
    entries that are not a constant zero; the products ω_r ω_c are there anyway)."""
    nz = [[not is_zero(a[r][c]) for c in range(3)] for r in range(3)]
    direct = sum(2 * sum(row) - 1 for row in nz if any(row)) + 9
    products = 0
    for r in range(3):
        s_, t = (r + 1) % 3, (r + 2) % 3
        terms = nz[t][r] + nz[s_][r] + (not is_zero(total(a[t][t], -a[s_][s_]))) + nz[s_][t]
        products += max(2 * terms - 1, 0) + nz[s_][t]
    return products < direct


def gyroscopic(a: Sequence[Sequence[Scalar]], omega: Vec) -> Vec:
    """ω × (A ω) for a symmetric A, from the products ω_r ω_c (shared with `spin`): entry r, with
    (r, s, t) cyclic, is A_tr ω_r ω_s − A_sr ω_r ω_t + (A_tt − A_ss) ω_s ω_t + A_st (ω_s² − ω_t²),
    where a constant A's A_tt − A_ss is one number. For a diagonal A that is three products
    against nine for ω × (A ω) formed directly; for a dense A it is no cheaper."""
    p = [[mul(omega[r], omega[c]) for c in range(3)] for r in range(3)]
    out: list[Scalar] = [0.0, 0.0, 0.0]
    for r in range(3):
        s_, t = (r + 1) % 3, (r + 2) % 3
        out[r] = total(
            mul(a[t][r], p[min(r, s_)][max(r, s_)]),
            -mul(a[s_][r], p[min(r, t)][max(r, t)]),
            mul(total(a[t][t], -a[s_][s_]), p[min(s_, t)][max(s_, t)]),
            mul(a[s_][t], total(p[s_][s_], -p[t][t])),
        )
    return (out[0], out[1], out[2])
