"""3-vector and spatial algebra over numbers and CasADi SX, skipping the products that constants make trivial.

Every algorithm of design/spatial/ is written with these helpers so that a constant 0 or ±1 in
a link's parameters or a joint's placement costs no operation: `mul` drops a product by 0 and
±1, and `add` drops constant-zero terms (−0.0 included). A vector is a tuple of three scalars;
a 3 × 3 matrix a sequence of three rows.

    Motion = (ω, υ)   a spatial motion: angular velocity [rad/s] and the linear velocity of the
                      frame's origin [m/s] (or their rates, or a motion subspace per unit velocity)
    Force  = (n, f)   a spatial force: moment about the frame's origin [N m] and force [N]
    Inertia           a spatial inertia about a frame's origin: mass m [kg], first moment h = m c
                      [kg m], rotational part about the origin [kg m²] (or anything of its shape)
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import casadi as ca

Scalar = float | ca.SX
Vec = tuple[Scalar, Scalar, Scalar]
Motion = tuple[Vec, Vec]  # a spatial motion (angular ω, linear υ at the frame's origin)
Force = tuple[Vec, Vec]  # a spatial force (moment n about the frame's origin, force f)
ZERO: Vec = (0.0, 0.0, 0.0)
AXES: tuple[Vec, Vec, Vec] = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))


def is_zero(x: Scalar) -> bool:
    """Whether x is a constant zero (a number; an SX is never taken for one)."""
    return isinstance(x, (int, float)) and x == 0.0


def mul(a: Scalar, b: Scalar) -> Scalar:
    """a b, without the products a constant 0 or ±1 makes trivial."""
    for x, y in ((a, b), (b, a)):
        if isinstance(x, (int, float)):
            if x == 0.0:
                return 0.0
            if x == 1.0:
                return y
            if x == -1.0:
                return -y
    return a * b


def total(*terms: Scalar) -> Scalar:
    """The sum, skipping constant zeros (a negated zero, −0.0, is one too)."""
    acc: Scalar = 0.0
    for t in terms:
        if is_zero(t):
            continue
        acc = t if is_zero(acc) else acc + t
    return acc


def add(u: Vec, v: Vec) -> Vec:
    return (total(u[0], v[0]), total(u[1], v[1]), total(u[2], v[2]))


def scale(s: Scalar, v: Vec) -> Vec:
    return (mul(s, v[0]), mul(s, v[1]), mul(s, v[2]))


def cross(u: Vec, v: Vec) -> Vec:
    return (
        total(mul(u[1], v[2]), -mul(u[2], v[1])),
        total(mul(u[2], v[0]), -mul(u[0], v[2])),
        total(mul(u[0], v[1]), -mul(u[1], v[0])),
    )


def dot(u: Vec, v: Vec) -> Scalar:
    return total(mul(u[0], v[0]), mul(u[1], v[1]), mul(u[2], v[2]))


def matvec(m: Sequence[Sequence[Scalar]], v: Vec, transpose: bool = False) -> Vec:
    """m v, or mᵀ v with `transpose`, for a 3 × 3 m given by rows."""
    if transpose:
        return tuple(total(*(mul(m[k][i], v[k]) for k in range(3))) for i in range(3))  # type: ignore[return-value]
    return tuple(total(*(mul(m[i][k], v[k]) for k in range(3))) for i in range(3))  # type: ignore[return-value]


def cols_times(cols: list[Vec], v: Vec) -> Vec:
    """R v for a 3 × 3 R given by its columns."""
    return add(add(scale(v[0], cols[0]), scale(v[1], cols[1])), scale(v[2], cols[2]))


def axis_index(axis: Sequence[Scalar]) -> int | None:
    """k when the axis is ±e_k exactly, None for an unaligned axis."""
    return next((k for k in range(3) if abs(float(axis[k])) == 1.0), None)


def motion_cross(v: Motion, w: Motion) -> Motion:
    """v × w = (ω × ω_w, ω × υ_w + υ × ω_w)."""
    return (cross(v[0], w[0]), add(cross(v[0], w[1]), cross(v[1], w[0])))


def force_cross(v: Motion, f: Force) -> Force:
    """v ×* f = (ω × n + υ × f, ω × f)."""
    return (add(cross(v[0], f[0]), cross(v[1], f[1])), cross(v[0], f[1]))


def add_force(a: Force, b: Force) -> Force:
    return (add(a[0], b[0]), add(a[1], b[1]))


@dataclass
class Inertia:
    """A spatial inertia about a frame's origin, or anything of its shape (its time derivative):
    mass m [kg], first moment h [kg m], rotational part `rot` (symmetric, about the origin) [kg m²]."""

    mass: Scalar
    first: Vec
    rot: list[list[Scalar]]
    # the axis k whose pseudo-inertia entry J_kk = ½ tr(A) − A_kk is zero by construction
    # (`regrouped` with `pseudo`), so that the link's moment skips it exactly
    j_zero: int | None = None

    def apply(self, w: Motion) -> Force:
        """I w: (I_o ω + h × υ, m υ − h × ω)."""
        om, up = w
        return (
            add(matvec(self.rot, om), cross(self.first, up)),
            add(scale(self.mass, up), cross(om, self.first)),
        )


def add_inertia(a: Inertia, b: Inertia) -> Inertia:
    return Inertia(
        total(a.mass, b.mass),
        add(a.first, b.first),
        [[total(a.rot[r][c], b.rot[r][c]) for c in range(3)] for r in range(3)],
    )


def parallel(t: Vec, h: Vec, m: Scalar) -> list[list[Scalar]]:
    """−[t]×[h]× − [h]×[t]× − m [t]×[t]×: the change of a body's inertia when the reference point
    moves by −t (body with first moment h about its old point)."""
    # −[a]×[b]× = (a·b) I − b aᵀ; so the sum is 2 (t·h) I − h tᵀ − t hᵀ + m ((t·t) I − t tᵀ),
    # whose diagonal entry r is 2 Σ t_k h_k + m Σ t_k² over the other two axes k (formed so, a
    # translation along one axis leaves that axis's entry an exact 0 instead of a sum that cancels)
    th = [mul(t[k], h[k]) for k in range(3)]
    mtt = [mul(m, mul(t[k], t[k])) for k in range(3)]
    out: list[list[Scalar]] = [[0.0] * 3 for _ in range(3)]
    for r in range(3):
        for c in range(3):
            if r == c:
                s_, u = (r + 1) % 3, (r + 2) % 3
                out[r][c] = total(mul(2.0, total(th[s_], th[u])), mtt[s_], mtt[u])
            else:
                out[r][c] = total(-mul(h[r], t[c]), -mul(t[r], h[c]), -mul(m, mul(t[r], t[c])))
    return out


def placed(e: Sequence[Sequence[Scalar]], t: Vec, y: Inertia) -> Inertia:
    """An inertia-shaped y of a frame placed at rotation e, translation t [m] in its parent, in the parent."""
    hq = matvec(e, y.first)
    cols = [matvec(e, (y.rot[0][c], y.rot[1][c], y.rot[2][c])) for c in range(3)]
    rows = [matvec(e, (cols[0][r], cols[1][r], cols[2][r])) for r in range(3)]
    par = parallel(t, hq, y.mass)
    rot = [[total(rows[min(r, c)][max(r, c)], par[min(r, c)][max(r, c)]) for c in range(3)] for r in range(3)]
    return Inertia(y.mass, add(hq, scale(y.mass, t)), rot)
