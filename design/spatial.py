"""Rigid-body dynamics of a spatial serial chain by recursive algorithms, written in CasADi SX.

The chain comes from a URDF (design/urdf.py). Everything is expressed in body (joint) frames, in
Pinocchio's conventions: joint i's frame sits at the constant placement (E_i, p_i) in its parent's
frame and then moves by its joint about or along its axis a_i. Each algorithm applies the constant
placement and the joint's rotation to each 3-vector in turn, rather than forming their symbolic
product; after `ca.cse` the graphs are a few hundred operations for a 6-joint arm.

    recursive Newton–Euler (RNEA)        τ = ID(q, q̇, q̈); C(q, q̇) q̇ = ID(q, q̇, 0) at g = 0; G(q) = ID(q, 0, 0)
    composite rigid-body algorithm (CRBA) M(q)
    C(q, q̇) = ½ ∂(C q̇)/∂q̇                the Christoffel C: C q̇ is a quadratic form in q̇ whose
                                          Christoffel symbols are symmetric, so its Jacobian is 2C,
                                          and Ṁ − 2C is skew-symmetric
    C(q, q̇) by body-level factorisation   the same C in O(n²) from composite inertias, their rates
                                          and momenta (Echeandia and Wensing 2021), without AD
    kinetic and potential energy          from the body velocities and world positions, for checks

The dynamics algorithms (not the energies) first hand to each parent link the part of a link's
inertia that its joint's rotation leaves unchanged (`regrouped`): the same dynamics from links
with no mass and fewer nonzero inertia entries, which the recursions' products then skip. A
placement that is a signed permutation times a turn about the joint's own axis is folded into
the joint angle (`kinematics`), and for numeric links the last joint's frame is turned about its
axis so that the last link's first moment has one in-plane component (`turn_tip`).

Link parameters may be numbers (folded into the graph) or SX symbols (the `*_param` functions):
per link its mass m, centre of mass c (3, in the joint frame) and inertia about the centre of mass
(6: xx, yy, zz, xy, xz, yz).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass

import casadi as ca
import numpy as np

from .model import Energies
from .urdf import Chain

Scalar = float | ca.SX
Vec = tuple[Scalar, Scalar, Scalar]


@dataclass
class LinkParams:
    """One link's inertial parameters; numbers or SX symbols."""

    mass: Scalar
    com: Vec
    inertia: tuple[Scalar, Scalar, Scalar, Scalar, Scalar, Scalar]  # about the com: xx, yy, zz, xy, xz, yz


def nominal(chain: Chain) -> list[LinkParams]:
    return [LinkParams(j.mass, j.com, j.inertia) for j in chain.joints]


def _zero(x: Scalar) -> bool:
    return isinstance(x, (int, float)) and x == 0.0


def _mul(a: Scalar, b: Scalar) -> Scalar:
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


def _sum(*terms: Scalar) -> Scalar:
    """The sum, skipping constant zeros (a negated zero, −0.0, is one too)."""
    acc: Scalar = 0.0
    for t in terms:
        if _zero(t):
            continue
        acc = t if _zero(acc) else acc + t
    return acc


def add(u: Vec, v: Vec) -> Vec:
    return (_sum(u[0], v[0]), _sum(u[1], v[1]), _sum(u[2], v[2]))


def scale(s: Scalar, v: Vec) -> Vec:
    return (_mul(s, v[0]), _mul(s, v[1]), _mul(s, v[2]))


def cross(u: Vec, v: Vec) -> Vec:
    return (
        _sum(_mul(u[1], v[2]), -_mul(u[2], v[1])),
        _sum(_mul(u[2], v[0]), -_mul(u[0], v[2])),
        _sum(_mul(u[0], v[1]), -_mul(u[1], v[0])),
    )


def dot(u: Vec, v: Vec) -> Scalar:
    return _sum(_mul(u[0], v[0]), _mul(u[1], v[1]), _mul(u[2], v[2]))


def _matvec(m: Sequence[Sequence[Scalar]], v: Vec, transpose: bool = False) -> Vec:
    if transpose:
        return tuple(_sum(*(_mul(m[k][i], v[k]) for k in range(3))) for i in range(3))  # type: ignore[return-value]
    return tuple(_sum(*(_mul(m[i][k], v[k]) for k in range(3))) for i in range(3))  # type: ignore[return-value]


class _JointMotion:
    """The rotation of one revolute joint by angle q about its axis, applied to vectors."""

    def __init__(self, axis: Vec, s: ca.SX, c: ca.SX):
        self.axis, self.s, self.c = axis, s, c
        self.k = next((k for k in range(3) if abs(float(axis[k])) == 1.0), None)
        self._double: tuple[Scalar, Scalar, Scalar, Scalar] | None = None

    def double_angle(self) -> tuple[Scalar, Scalar, Scalar, Scalar]:
        """s², s c, 2 s c, c² − s² of an axis-aligned joint, s signed by the axis direction."""
        if self._double is None:
            s = self.s if float(self.axis[self.k or 0]) > 0 else -self.s
            ss, sc = s * s, s * self.c
            self._double = (ss, sc, sc + sc, 1.0 - (ss + ss))
        return self._double

    def apply(self, v: Vec, inverse: bool = False) -> Vec:
        """R v, or Rᵀ v with `inverse` (R rotates the joint's child frame into the joint frame)."""
        s = -self.s if inverse else self.s
        if self.k is not None:  # an axis-aligned joint: a plane rotation, sign by the axis direction
            k = self.k
            s = s if float(self.axis[k]) > 0 else -s
            i, j = (k + 1) % 3, (k + 2) % 3
            out: list[Scalar] = [0.0, 0.0, 0.0]
            out[k] = v[k]
            out[i] = _sum(_mul(self.c, v[i]), -_mul(s, v[j]))
            out[j] = _sum(_mul(s, v[i]), _mul(self.c, v[j]))
            return (out[0], out[1], out[2])
        # Rodrigues: R v = c v + s (a × v) + (1 − c)(a · v) a
        a = self.axis
        av = dot(a, v)
        return add(add(scale(self.c, v), scale(s, cross(a, v))), scale(_mul(1.0 - self.c, av), a))


@dataclass
class Kinematics:
    """Per joint: how vectors move between its frame and its parent's."""

    chain: Chain
    q: ca.SX
    motions: list[_JointMotion | None]  # None for prismatic joints
    # the constant rotation applied after each joint's motion: its placement's, or the identity
    # where the placement turns about the joint's own axis and is folded into its angle
    placements: list[tuple[Vec, Vec, Vec]]

    def to_child(self, i: int, v: Vec) -> Vec:
        """A parent-frame vector in joint i's frame (rotation only)."""
        w = _matvec(self.placements[i], v, transpose=True)
        m = self.motions[i]
        return m.apply(w, inverse=True) if m is not None else w

    def to_parent(self, i: int, v: Vec) -> Vec:
        """A joint-i-frame vector in the parent's frame (rotation only)."""
        m = self.motions[i]
        w = m.apply(v) if m is not None else v
        return _matvec(self.placements[i], w)

    def sym_to_parent(self, i: int, a: Sequence[Sequence[Scalar]]) -> list[list[Scalar]]:
        """R a Rᵀ for a symmetric 3 × 3 a of joint i's frame (R = placement rotation · joint rotation).

        The joint's plane rotation by q uses the double angle: with δ = a_ii − a_jj in its plane
        (i, j), a'_ii = a_ii − (δ s² + 2 s c a_ij), a'_jj = a_jj + (same), a'_ij = δ s c + (c² − s²) a_ij,
        five operations per joint for s², s c, 2 s c, c² − s² shared by every matrix it moves, and
        fifteen per matrix instead of the twenty-seven of rotating its columns and then its rows."""
        m = self.motions[i]
        b = [list(row) for row in a]
        if m is not None and m.k is not None:
            k = m.k
            ii, jj = (k + 1) % 3, (k + 2) % 3
            ss, sc, s2, c2 = m.double_angle()
            d = _sum(b[ii][ii], -b[jj][jj])
            x = _sum(_mul(d, ss), _mul(b[ii][jj], s2))
            out = [[0.0] * 3 for _ in range(3)]  # type: list[list[Scalar]]
            out[k][k] = b[k][k]
            out[ii][ii] = _sum(b[ii][ii], -x)
            out[jj][jj] = _sum(b[jj][jj], x)
            out[ii][jj] = out[jj][ii] = _sum(_mul(d, sc), _mul(b[ii][jj], c2))
            col = m.apply((b[0][k], b[1][k], b[2][k]))  # the plane rotation of column k
            for r in (ii, jj):
                out[r][k] = out[k][r] = col[r]
            b = out
        elif m is not None:
            cols = [m.apply((b[0][c], b[1][c], b[2][c])) for c in range(3)]
            b = [list(m.apply((cols[0][r], cols[1][r], cols[2][r]))) for r in range(3)]
        e = self.placements[i]
        cols2 = [_matvec(e, (b[0][c], b[1][c], b[2][c])) for c in range(3)]  # E b
        rows = [_matvec(e, (cols2[0][r], cols2[1][r], cols2[2][r])) for r in range(3)]  # (E b) Eᵀ, row r
        return [[rows[min(r, c)][max(r, c)] for c in range(3)] for r in range(3)]

    def offset(self, i: int) -> Vec:
        """Joint i's origin in the parent's frame."""
        jt = self.chain.joints[i]
        if self.motions[i] is not None:
            return jt.translation
        return add(jt.translation, _matvec(jt.rotation, scale(self.q[i], jt.axis)))


def kinematics(chain: Chain, q: ca.SX) -> Kinematics:
    motions: list[_JointMotion | None] = []
    placements: list[tuple[Vec, Vec, Vec]] = []
    for i, jt in enumerate(chain.joints):
        e: tuple[Vec, Vec, Vec] = (jt.rotation[0], jt.rotation[1], jt.rotation[2])
        if jt.kind != "revolute":
            motions.append(None)
            placements.append(e)
            continue
        folded = _placement_angle(jt.axis, jt.rotation)
        angle = q[i] if folded is None else q[i] + folded[1]
        motions.append(_JointMotion(jt.axis, ca.sin(angle), ca.cos(angle)))
        placements.append(e if folded is None else folded[0])
    return Kinematics(chain, q, motions, placements)


def _placement_angle(axis: Vec, e: Sequence[Sequence[float]]) -> tuple[tuple[Vec, Vec, Vec], float] | None:
    """(P, θ₀) when the placement rotation is e = P R_k(θ₀), θ₀ ≠ 0, for the joint's axis a = ±e_k
    and a P whose entries are exactly 0 or ±1 (the identity when e turns about the joint's own
    axis), None otherwise. Then e R_a(q) = P R_a(q ± θ₀) (rotations about one axis commute), and
    the joint's sine and cosine of q ± θ₀ replace applying e's fractional entries to every vector
    that crosses the joint: the UR5's shoulder and wrist placements, (0, π/2 − 4.9e-12, 0) about
    their y axes, each cost four products per vector otherwise."""
    k = next((k for k in range(3) if abs(float(axis[k])) == 1.0), None)
    if k is None or all(float(x) in (0.0, 1.0, -1.0) for row in e for x in row):
        return None
    i, j = (k + 1) % 3, (k + 2) % 3

    def col(c: int) -> list[float]:
        return [float(e[r][c]) for r in range(3)]

    pk = col(k)
    if sorted(abs(x) for x in pk) != [0.0, 0.0, 1.0]:
        return None
    # P e_i: e_i itself when P can be the identity, else the first axis orthogonal to P e_k
    r = i if pk[k] == 1.0 else next(x for x in range(3) if pk[x] == 0.0)
    pi = [1.0 if x == r else 0.0 for x in range(3)]
    pj = [pk[(x + 1) % 3] * pi[(x + 2) % 3] - pk[(x + 2) % 3] * pi[(x + 1) % 3] for x in range(3)]  # P e_k × P e_i
    ci, cj = col(i), col(j)
    c = sum(a * b for a, b in zip(ci, pi, strict=True))
    s = sum(a * b for a, b in zip(ci, pj, strict=True))
    exact = all(ci[x] == c * pi[x] + s * pj[x] and cj[x] == -s * pi[x] + c * pj[x] for x in range(3))
    if not exact or abs(c * c + s * s - 1.0) > 4e-16 or (c == 1.0 and s == 0.0):
        return None
    cols = {k: pk, i: pi, j: pj}
    p = tuple((cols[0][x], cols[1][x], cols[2][x]) for x in range(3))
    return p, math.atan2(s, c) * (1.0 if float(axis[k]) > 0 else -1.0)  # type: ignore[return-value]


def turn_tip(chain: Chain, params: Sequence[LinkParams]) -> tuple[Chain, list[LinkParams]]:
    """The same arm with the last joint's frame turned about its axis (numeric parameters): by the
    angle φ that lays the last link's first moment in the joint's plane along one axis, so that
    its other in-plane component is an exact 0 that every algorithm skips. The turn is a constant
    R_k(φ) after the placement, which `kinematics` folds into the joint angle (see
    `_placement_angle`); nothing downstream of the last link sees its frame."""
    jt = chain.joints[-1]
    k = next((k for k in range(3) if abs(float(jt.axis[k])) == 1.0), None)
    p = params[-1]
    if jt.kind != "revolute" or k is None or not all(isinstance(x, float) for x in (p.mass, *p.com, *p.inertia)):
        return chain, list(params)
    i, j = (k + 1) % 3, (k + 2) % 3
    com = np.array(p.com, dtype=float)
    if com[j] == 0.0 or float(p.mass) == 0.0:
        return chain, list(params)
    phi = math.atan2(com[j], com[i])
    rot = np.eye(3)
    rot[i, i], rot[i, j], rot[j, i], rot[j, j] = math.cos(phi), -math.sin(phi), math.sin(phi), math.cos(phi)  # R_k(φ)
    xx, yy, zz, xy, xz, yz = (float(x) for x in p.inertia)
    tensor = rot.T @ np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]]) @ rot
    c2 = rot.T @ com
    c2[j] = 0.0
    e = np.array(jt.rotation, dtype=float) @ rot
    if _placement_angle(jt.axis, e.tolist()) is None:
        return chain, list(params)
    turned = LinkParams(
        float(p.mass),
        (float(c2[0]), float(c2[1]), float(c2[2])),
        (tensor[0, 0], tensor[1, 1], tensor[2, 2], tensor[0, 1], tensor[0, 2], tensor[1, 2]),
    )
    joint = dataclasses.replace(jt, rotation=tuple((float(r[0]), float(r[1]), float(r[2])) for r in e))
    return dataclasses.replace(chain, joints=(*chain.joints[:-1], joint)), [*params[:-1], turned]


def _inertia_matrix(p: LinkParams) -> list[list[Scalar]]:
    """The link's rotational inertia about its joint frame's origin: I_c − m [c]×[c]×."""
    xx, yy, zz, xy, xz, yz = p.inertia
    cx, cy, cz = p.com
    m = p.mass

    def par(a: Scalar, b: Scalar) -> Scalar:
        return _mul(m, _mul(a, b))

    return [
        [_sum(xx, par(cy, cy), par(cz, cz)), _sum(xy, -par(cx, cy)), _sum(xz, -par(cx, cz))],
        [_sum(xy, -par(cx, cy)), _sum(yy, par(cx, cx), par(cz, cz)), _sum(yz, -par(cy, cz))],
        [_sum(xz, -par(cx, cz)), _sum(yz, -par(cy, cz)), _sum(zz, par(cx, cx), par(cy, cy))],
    ]


def regrouped(chain: Chain, params: Sequence[LinkParams], pseudo: bool = False) -> list[_Inertia]:
    """Each link's spatial inertia about its joint frame's origin, with the part that does not
    move with its joint handed to the parent link (the grouping of Khalil and Kleinfinger).

    About an axis-aligned revolute joint k, the part (m, h_k e_k, a (1 − e_k e_kᵀ)) of the link's
    inertia (m, h, A), for any a, is unchanged by the joint's rotation and has no moment of
    inertia about the axis: attached to the parent instead, at the joint's constant placement, it
    moves exactly as before and exerts no torque on the joint, so every joint torque, M, C and G,
    and the energies are the same. What stays is (0, h − h_k e_k, A − a (1 − e_k e_kᵀ)): no mass
    and no first moment along the axis, which the recursions then skip. a = A_ss for the next axis
    s leaves A_ss = 0; with `pseudo`, for the links where `_moment` is then cheaper, a = J_kk =
    ½ (A_ss + A_tt − A_kk) leaves the pseudo-inertia's J_kk = 0 instead. The first joint's part
    moves onto the fixed base and drops out. Prismatic and unaligned joints keep their links whole."""
    body = [_Inertia(p.mass, scale(p.mass, p.com), _inertia_matrix(p)) for p in params]
    for i in reversed(range(len(chain.joints))):
        jt = chain.joints[i]
        k = next((k for k in range(3) if abs(float(jt.axis[k])) == 1.0), None)
        if jt.kind != "revolute" or k is None:
            continue
        b = body[i]
        s_, t_ = (k + 1) % 3, (k + 2) % 3
        options = []
        for use_j in (False, True) if pseudo else (False,):
            a = _mul(0.5, _sum(b.rot[s_][s_], b.rot[t_][t_], -b.rot[k][k])) if use_j else b.rot[s_][s_]
            kept_first = list(b.first)
            kept_first[k] = 0.0
            kept_rot = [list(row) for row in b.rot]
            kept_rot[s_][s_] = _sum(b.rot[s_][s_], -a) if use_j else 0.0
            kept_rot[t_][t_] = _sum(b.rot[t_][t_], -a)
            kept = _Inertia(0.0, (kept_first[0], kept_first[1], kept_first[2]), kept_rot, k if use_j else None)
            options.append((a, kept))
        a, body[i] = min(options, key=lambda o: _link_force_cost(o[1])) if pseudo else options[0]
        if i > 0:
            moved_first: list[Scalar] = [0.0, 0.0, 0.0]
            moved_first[k] = b.first[k]
            moved_rot: list[list[Scalar]] = [[0.0] * 3 for _ in range(3)]
            moved_rot[s_][s_] = moved_rot[t_][t_] = a
            moved = _Inertia(b.mass, (moved_first[0], moved_first[1], moved_first[2]), moved_rot)
            body[i - 1] = _add_inertia(body[i - 1], _placed(jt.rotation, jt.translation, moved))
    return body


def _link_force(b: _Inertia, omega: Vec, alpha: Vec, acc: Vec) -> tuple[Vec, Vec, list[list[Scalar]]]:
    """The force and moment (about its origin) that move a link at ω, α with its origin
    accelerating at `acc`: f = m a + U h, n = A α + ω × (A ω) + h × a; and U (see `_spin`)."""
    u = _spin(omega, alpha)
    f = add(scale(b.mass, acc), _matvec(u, b.first))
    io = b.rot
    if b.j_zero is not None:
        moment = _moment(u, omega, io, b.j_zero)
    elif _products_pay(io):
        moment = add(_matvec(io, alpha), _gyroscopic(io, omega))
    else:
        moment = add(_matvec(io, alpha), cross(omega, _matvec(io, omega)))
    return f, add(moment, cross(b.first, acc)), u


def _link_force_cost(b: _Inertia) -> int:
    """The operations of `_link_force` for general ω, α, a, U's included."""
    x = ca.SX.sym("x", 9)
    f, nn, _ = _link_force(b, (x[0], x[1], x[2]), (x[3], x[4], x[5]), (x[6], x[7], x[8]))
    fn = ca.Function("link", [x], [ca.vertcat(*[ca.SX(v) for v in (*f, *nn)])], {"allow_free": True})
    skip = (ca.OP_INPUT, ca.OP_OUTPUT, ca.OP_CONST, ca.OP_ASSIGN)
    return sum(1 for k in range(fn.n_instructions()) if fn.instruction_id(k) not in skip)


def _placed(e: Sequence[Sequence[Scalar]], t: Vec, y: _Inertia) -> _Inertia:
    """An inertia-shaped y of a frame placed at rotation e, translation t in its parent, in the parent."""
    hq = _matvec(e, y.first)
    cols = [_matvec(e, (y.rot[0][c], y.rot[1][c], y.rot[2][c])) for c in range(3)]
    rows = [_matvec(e, (cols[0][r], cols[1][r], cols[2][r])) for r in range(3)]
    par = _parallel(t, hq, y.mass)
    rot = [[_sum(rows[min(r, c)][max(r, c)], par[min(r, c)][max(r, c)]) for c in range(3)] for r in range(3)]
    return _Inertia(y.mass, add(hq, scale(y.mass, t)), rot)


def rnea(
    chain: Chain, params: Sequence[LinkParams], q: ca.SX, qd: ca.SX | None, qdd: ca.SX | None, gravity: Vec
) -> ca.SX:
    """τ = M(q) q̈ + C(q, q̇) q̇ + G(q) by recursive Newton–Euler; qd or qdd None means zero."""
    n = len(chain.joints)
    kin = kinematics(chain, q)
    body = regrouped(chain, params, pseudo=True)
    zero: Vec = (0.0, 0.0, 0.0)
    omega, alpha = zero, zero
    acc: Vec = scale(-1.0, gravity)  # the base accelerates upwards instead of gravity pulling down
    u = _spin(zero, zero)
    forces: list[tuple[Vec, Vec]] = []
    for i, jt in enumerate(chain.joints):
        a_at = add(acc, _matvec(u, jt.translation))  # + α × t + ω × (ω × t)
        w, al, ac = kin.to_child(i, omega), kin.to_child(i, alpha), kin.to_child(i, a_at)
        qdi = qd[i] if qd is not None else 0.0
        qddi = qdd[i] if qdd is not None else 0.0
        if jt.kind == "revolute":
            omega_i = add(w, scale(qdi, jt.axis))
            alpha_i = add(add(al, scale(qddi, jt.axis)), cross(w, scale(qdi, jt.axis)))
            acc_i = ac
        else:
            d = scale(q[i], jt.axis)
            dd = scale(qdi, jt.axis)
            omega_i, alpha_i = w, al
            acc_i = add(
                add(ac, scale(qddi, jt.axis)),
                add(add(cross(al, d), cross(w, cross(w, d))), scale(2.0, cross(w, dd))),
            )
        f, nn, u = _link_force(body[i], omega_i, alpha_i, acc_i)
        forces.append((f, nn))
        omega, alpha, acc = omega_i, alpha_i, acc_i
    tau: list[Scalar] = [0.0] * n
    f_child: Vec | None = None
    n_child: Vec = zero
    for i in reversed(range(n)):
        f, nn = forces[i]
        if f_child is not None:
            # the child's moment and force, moved to this frame and about this joint's origin
            nc, fc = _force_to_parent(kin, i + 1, (n_child, f_child))
            f, nn = add(f, fc), add(nn, nc)
        jt = chain.joints[i]
        tau[i] = dot(jt.axis, nn if jt.kind == "revolute" else f)
        f_child, n_child = f, nn
    return ca.vertcat(*[ca.SX(x) for x in tau])


def _spin(omega: Vec, alpha: Vec) -> list[list[Scalar]]:
    """U = [α]× + [ω]×[ω]×, so that U x = α × x + ω × (ω × x): the acceleration of a point at x on
    a body turning at ω, α about the frame's origin. Its entries are the six products ω_r ω_c and
    α; one U serves both the link's force (U h) and its child's origin (U t)."""
    p = [[_mul(omega[r], omega[c]) for c in range(3)] for r in range(3)]
    out: list[list[Scalar]] = [[0.0] * 3 for _ in range(3)]
    for r in range(3):
        s_, t = (r + 1) % 3, (r + 2) % 3
        out[r][r] = -_sum(p[s_][s_], p[t][t])
        out[r][s_] = _sum(p[min(r, s_)][max(r, s_)], -alpha[t])
        out[s_][r] = _sum(p[min(r, s_)][max(r, s_)], alpha[t])
    return out


def _moment(u: Sequence[Sequence[Scalar]], omega: Vec, a: Sequence[Sequence[Scalar]], j_zero: int) -> Vec:
    """A α + ω × (A ω) = ∫ r × (U r) dm, the moment about the origin that turning at U takes:
    with the pseudo-inertia J = ∫ r rᵀ dm = ½ tr(A) 1 − A, entry r is (U J)_ts − (U J)_st for
    (r, s, t) cyclic, which reuses U and skips J's zeros; J_kk of axis `j_zero` is zero by
    construction (`regrouped`) and is set so exactly."""
    tr = _mul(0.5, _sum(a[0][0], a[1][1], a[2][2]))
    j = [[_sum(tr, -a[r][c]) if r == c else -a[r][c] for c in range(3)] for r in range(3)]
    j[j_zero][j_zero] = 0.0
    diag = [_mul(omega[r], omega[r]) for r in range(3)]

    def uj(r: int, c: int) -> Scalar:
        # U's diagonal −(ω_s² + ω_t²) may be shifted by |ω|² to ω_r² (the product U has), since a
        # multiple of 1 adds only a symmetric c J, which (U J)_ts − (U J)_st cancels
        return _sum(*(_mul(diag[r] if k == r else u[r][k], j[k][c]) for k in range(3)))

    out: list[Scalar] = [0.0, 0.0, 0.0]
    for r in range(3):
        s_, t = (r + 1) % 3, (r + 2) % 3
        out[r] = _sum(uj(t, s_), -uj(s_, t))
    return (out[0], out[1], out[2])


def _products_pay(a: Sequence[Sequence[Scalar]]) -> bool:
    """Whether `_gyroscopic` takes fewer operations than ω × (A ω) for this A (counting the
    entries that are not a constant zero; the products ω_r ω_c are there anyway)."""
    nz = [[not _zero(a[r][c]) for c in range(3)] for r in range(3)]
    direct = sum(2 * sum(row) - 1 for row in nz if any(row)) + 9
    products = 0
    for r in range(3):
        s_, t = (r + 1) % 3, (r + 2) % 3
        terms = nz[t][r] + nz[s_][r] + (not _zero(_sum(a[t][t], -a[s_][s_]))) + nz[s_][t]
        products += max(2 * terms - 1, 0) + nz[s_][t]
    return products < direct


def _gyroscopic(a: Sequence[Sequence[Scalar]], omega: Vec) -> Vec:
    """ω × (A ω) for a symmetric A, from the products ω_r ω_c (shared with `_spin`): entry r, with
    (r, s, t) cyclic, is A_tr ω_r ω_s − A_sr ω_r ω_t + (A_tt − A_ss) ω_s ω_t + A_st (ω_s² − ω_t²),
    where a constant A's A_tt − A_ss is one number. For a diagonal A that is three products
    against nine for ω × (A ω) formed directly; for a dense A it is no cheaper."""
    p = [[_mul(omega[r], omega[c]) for c in range(3)] for r in range(3)]
    out: list[Scalar] = [0.0, 0.0, 0.0]
    for r in range(3):
        s_, t = (r + 1) % 3, (r + 2) % 3
        out[r] = _sum(
            _mul(a[t][r], p[min(r, s_)][max(r, s_)]),
            -_mul(a[s_][r], p[min(r, t)][max(r, t)]),
            _mul(_sum(a[t][t], -a[s_][s_]), p[min(s_, t)][max(s_, t)]),
            _mul(a[s_][t], _sum(p[s_][s_], -p[t][t])),
        )
    return (out[0], out[1], out[2])


def crba(chain: Chain, params: Sequence[LinkParams], q: ca.SX) -> ca.SX:
    """M(q) by the composite rigid-body algorithm."""
    n = len(chain.joints)
    kin = kinematics(chain, q)
    # composite inertia of the subtree at joint i, in joint i's frame: mass, first moment m c,
    # rotational inertia about the frame's origin
    body = regrouped(chain, params)
    mass: list[Scalar] = [b.mass for b in body]
    first: list[Vec] = [b.first for b in body]
    rot: list[list[list[Scalar]]] = [[list(row) for row in b.rot] for b in body]
    for i in reversed(range(1, n)):
        # move the subtree of i into i − 1's frame and add it
        t = kin.offset(i)
        hq = kin.to_parent(i, first[i])
        rows = kin.sym_to_parent(i, rot[i])  # R I Rᵀ
        mi = mass[i]
        par = _parallel(t, hq, mi)
        for r in range(3):
            for c in range(3):  # R I Rᵀ is symmetric: only its upper triangle is computed
                lo, hi = min(r, c), max(r, c)
                rot[i - 1][r][c] = _sum(rot[i - 1][r][c], rows[lo][hi], par[lo][hi])
        first[i - 1] = add(first[i - 1], add(hq, scale(mi, t)))
        mass[i - 1] = _sum(mass[i - 1], mi)
    m = ca.SX.zeros(n, n)
    for i, jt in enumerate(chain.joints):
        # the momentum of subtree i under a unit motion of joint i, about i's origin
        if jt.kind == "revolute":
            lin = cross(jt.axis, first[i])
            ang = _matvec(rot[i], jt.axis)
        else:
            lin = scale(mass[i], jt.axis)
            ang = cross(first[i], jt.axis)
        m[i, i] = dot(jt.axis, ang if jt.kind == "revolute" else lin)
        for j in reversed(range(i)):
            ang, lin = _force_to_parent(kin, j + 1, (ang, lin))  # carry it to joint j's frame
            jj = chain.joints[j]
            m[j, i] = dot(jj.axis, ang if jj.kind == "revolute" else lin)
            m[i, j] = m[j, i]
    return m


Motion = tuple[Vec, Vec]  # a spatial motion (angular ω, linear υ at the frame's origin)
Force = tuple[Vec, Vec]  # a spatial force (moment n about the frame's origin, force f)


@dataclass
class _Inertia:
    """A spatial inertia about a frame's origin, or anything of its shape (its time derivative):
    mass m, first moment h, rotational part `rot` (symmetric, about the origin)."""

    mass: Scalar
    first: Vec
    rot: list[list[Scalar]]
    # the axis k whose pseudo-inertia entry J_kk = ½ tr(A) − A_kk is zero by construction
    # (`regrouped` with `pseudo`), so that `_moment` skips it exactly
    j_zero: int | None = None

    def apply(self, w: Motion) -> Force:
        """I w: (I_o ω + h × υ, m υ − h × ω)."""
        om, up = w
        return (
            add(_matvec(self.rot, om), cross(self.first, up)),
            add(scale(self.mass, up), cross(om, self.first)),
        )


def _motion_cross(v: Motion, w: Motion) -> Motion:
    """v × w = (ω × ω_w, ω × υ_w + υ × ω_w)."""
    return (cross(v[0], w[0]), add(cross(v[0], w[1]), cross(v[1], w[0])))


def _force_cross(v: Motion, f: Force) -> Force:
    """v ×* f = (ω × n + υ × f, ω × f)."""
    return (add(cross(v[0], f[0]), cross(v[1], f[1])), cross(v[0], f[1]))


def _force_to_parent(kin: Kinematics, i: int, f: Force) -> Force:
    """A force in joint i's frame, about joint i's origin, in its parent's frame and about its origin."""
    lin = kin.to_parent(i, f[1])
    return (add(kin.to_parent(i, f[0]), cross(kin.offset(i), lin)), lin)


def _inertia_to_parent(kin: Kinematics, i: int, y: _Inertia) -> _Inertia:
    """An inertia-shaped quantity of joint i's frame in its parent's frame, about the parent's origin."""
    t = kin.offset(i)
    hq = kin.to_parent(i, y.first)
    rows = kin.sym_to_parent(i, y.rot)
    par = _parallel(t, hq, y.mass)
    rot = [[_sum(rows[min(r, c)][max(r, c)], par[min(r, c)][max(r, c)]) for c in range(3)] for r in range(3)]
    return _Inertia(y.mass, add(hq, scale(y.mass, t)), rot)


def _add_inertia(a: _Inertia, b: _Inertia) -> _Inertia:
    return _Inertia(
        _sum(a.mass, b.mass),
        add(a.first, b.first),
        [[_sum(a.rot[r][c], b.rot[r][c]) for c in range(3)] for r in range(3)],
    )


def _rate(y: _Inertia, v: Motion) -> _Inertia:
    """v ×* Y − Y v×: the rate of change of an inertia-shaped Y about a fixed point at its frame's
    origin as its frame moves with velocity v = (ω, υ): mass 0, first moment m υ + ω × h, and
    rotational part [ω]× A − A [ω]× − h υᵀ − υ hᵀ + 2 (h · υ) 1, formed entry by entry: the
    diagonal is 2 (([ω]× A)_rr + h_s υ_s + h_t υ_t) over the other two axes s, t, and entry
    (r, c) with t the third axis is ω_t (A_rr − A_cc) + ω_c A_tc − ω_r A_tr − h_r υ_c − υ_r h_c
    (a nominal link's A_rr − A_cc is one constant)."""
    om, up = v
    h, a = y.first, y.rot
    hu = [_mul(h[k], up[k]) for k in range(3)]
    rot: list[list[Scalar]] = [[0.0] * 3 for _ in range(3)]
    for r in range(3):
        s_, t = (r + 1) % 3, (r + 2) % 3
        w = _sum(_mul(om[s_], a[t][r]), -_mul(om[t], a[s_][r]), hu[s_], hu[t])
        rot[r][r] = _mul(2.0, w)
        c = s_
        x = _sum(
            _mul(om[t], _sum(a[r][r], -a[c][c])),
            _mul(om[c], a[t][c]),
            -_mul(om[r], a[t][r]),
            -_mul(h[r], up[c]),
            -_mul(up[r], h[c]),
        )
        rot[r][c] = rot[c][r] = x
    return _Inertia(0.0, add(scale(y.mass, up), cross(om, h)), rot)


def coriolis_matrix(chain: Chain, params: Sequence[LinkParams], q: ca.SX, qd: ca.SX) -> ca.SX:
    """The Christoffel C(q, q̇) by the body-level factorisation of Echeandia and Wensing (2021):
    C_ij = J_iᵀ (B_c J_j + I_c J̇_j) over the composite body c of the later joint of i, j, where
    B(v) = ½ (v ×* I + (I v) ×̄* − I v×) is each body's Coriolis matrix and J̇_j = v_j × S_j.
    Summed over a composite, B w = ½ (İ w + w ×* p) with İ its inertia rate (the sum of the
    bodies' v ×* I − I v×) and p its momentum, and Bᵀ w = ½ (İ w − w ×* p): so no 6 × 6 B is
    formed. Per joint j, in its frame, three forces

        F_j = ½ İ S_j + ½ S_j ×* p + I D_j,   G_j = ½ İ S_j − ½ S_j ×* p,   H_j = I S_j,

    with D_j = v_j × S_j, give C_jj = S_j · F_j and, carried to each earlier joint i's frame like
    the CRBA's forces, C_ij = S_i · F_j and C_ji = S_i · G_j + D_i · H_j. The halves ½ İ and ½ p
    come from halved link parameters, which a nominal link folds into its constants."""
    n = len(chain.joints)
    kin = kinematics(chain, q)
    zero: Vec = (0.0, 0.0, 0.0)
    subspace: list[Motion] = []
    vel: list[Motion] = []
    omega, up = zero, zero
    for i, jt in enumerate(chain.joints):
        w = kin.to_child(i, omega)
        u = kin.to_child(i, add(up, cross(omega, kin.offset(i))))
        if jt.kind == "revolute":
            s: Motion = (jt.axis, zero)
            omega, up = add(w, scale(qd[i], jt.axis)), u
        else:
            s = (zero, jt.axis)
            omega, up = w, add(u, scale(qd[i], jt.axis))
        subspace.append(s)
        vel.append((omega, up))
    inertia = regrouped(chain, params)
    halves = [
        _Inertia(_mul(0.5, b.mass), scale(0.5, b.first), [[_mul(0.5, x) for x in row] for row in b.rot])
        for b in inertia
    ]
    rate = [_rate(y, vel[i]) for i, y in enumerate(halves)]  # ½ İ
    momentum = [y.apply(vel[i]) for i, y in enumerate(halves)]  # ½ p
    for i in reversed(range(1, n)):
        inertia[i - 1] = _add_inertia(inertia[i - 1], _inertia_to_parent(kin, i, inertia[i]))
        rate[i - 1] = _add_inertia(rate[i - 1], _inertia_to_parent(kin, i, rate[i]))
        momentum[i - 1] = _add_force(momentum[i - 1], _force_to_parent(kin, i, momentum[i]))

    def fdot(m: Motion, f: Force) -> Scalar:
        return _sum(dot(m[0], f[0]), dot(m[1], f[1]))

    d = [_motion_cross(vel[j], subspace[j]) for j in range(n)]
    c = ca.SX.zeros(n, n)
    for j in range(n):
        s = subspace[j]
        y, qx = rate[j].apply(s), _force_cross(s, momentum[j])  # ½ İ S, ½ S ×* p
        f = _add_force(_add_force(y, qx), inertia[j].apply(d[j]))
        g = _add_force(y, (scale(-1.0, qx[0]), scale(-1.0, qx[1])))
        h = inertia[j].apply(s)
        c[j, j] = fdot(s, f)
        for i in reversed(range(j)):
            f, g, h = (_force_to_parent(kin, i + 1, x) for x in (f, g, h))
            c[i, j] = fdot(subspace[i], f)
            c[j, i] = _sum(fdot(subspace[i], g), fdot(d[i], h))
    return c


def _add_force(a: Force, b: Force) -> Force:
    return (add(a[0], b[0]), add(a[1], b[1]))


def _parallel(t: Vec, h: Vec, m: Scalar) -> list[list[Scalar]]:
    """−[t]×[h]× − [h]×[t]× − m [t]×[t]×: the change of a body's inertia when the reference point
    moves by −t (body with first moment h about its old point)."""
    # −[a]×[b]× = (a·b) I − b aᵀ; so the sum is 2 (t·h) I − h tᵀ − t hᵀ + m ((t·t) I − t tᵀ),
    # whose diagonal entry r is 2 Σ t_k h_k + m Σ t_k² over the other two axes k (formed so, a
    # translation along one axis leaves that axis's entry an exact 0 instead of a sum that cancels)
    th = [_mul(t[k], h[k]) for k in range(3)]
    mtt = [_mul(m, _mul(t[k], t[k])) for k in range(3)]
    out: list[list[Scalar]] = [[0.0] * 3 for _ in range(3)]
    for r in range(3):
        for c in range(3):
            if r == c:
                s_, u = (r + 1) % 3, (r + 2) % 3
                out[r][c] = _sum(_mul(2.0, _sum(th[s_], th[u])), mtt[s_], mtt[u])
            else:
                out[r][c] = _sum(-_mul(h[r], t[c]), -_mul(t[r], h[c]), -_mul(m, _mul(t[r], t[c])))
    return out


def energies(chain: Chain, params: Sequence[LinkParams], q: ca.SX, qd: ca.SX, gravity: Vec) -> Energies:
    """T = Σ ½ (m |v|² + 2 v · (ω × m c) + ωᵀ I_o ω) from the body velocities, and V = −Σ g · (m p + R m c)
    from the world positions: independent of the RNEA and CRBA, so the checks can compare."""
    kin = kinematics(chain, q)
    zero: Vec = (0.0, 0.0, 0.0)
    omega, vel = zero, zero
    rot: list[Vec] = [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]  # columns of R_world
    pos = zero
    kinetic: Scalar = 0.0
    potential: Scalar = 0.0
    for i, jt in enumerate(chain.joints):
        t = kin.offset(i)
        v_at = add(vel, cross(omega, t))
        w, v = kin.to_child(i, omega), kin.to_child(i, v_at)
        if jt.kind == "revolute":
            omega_i, vel_i = add(w, scale(qd[i], jt.axis)), v
        else:
            omega_i, vel_i = w, add(v, scale(qd[i], jt.axis))
        # world pose of frame i: p += R t, R = R · (placement rotation · joint rotation)
        pos = add(pos, _cols_times(rot, t))
        rot = [_cols_times(rot, kin.to_parent(i, e)) for e in ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))]
        p = params[i]
        h = scale(p.mass, p.com)
        io = _inertia_matrix(p)
        kinetic = _sum(
            kinetic,
            _mul(0.5, _mul(p.mass, dot(vel_i, vel_i))),
            dot(vel_i, cross(omega_i, h)),
            _mul(0.5, dot(omega_i, _matvec(io, omega_i))),
        )
        potential = _sum(potential, -dot(gravity, add(scale(p.mass, pos), _cols_times(rot, h))))
        omega, vel = omega_i, vel_i
    return Energies(kinetic=ca.SX(kinetic), potential=ca.SX(potential))


def _cols_times(cols: list[Vec], v: Vec) -> Vec:
    return add(add(scale(v[0], cols[0]), scale(v[1], cols[1])), scale(v[2], cols[2]))


def _spatial_inertia(b: _Inertia) -> ca.SX:
    """The 6 × 6 spatial inertia about the joint frame's origin, motion order (ω, v)."""
    io, h = b.rot, b.first
    hx = ca.SX(3, 3)
    hx[0, 1], hx[0, 2], hx[1, 0], hx[1, 2], hx[2, 0], hx[2, 1] = -h[2], h[1], h[2], -h[0], -h[1], h[0]
    out = ca.SX(6, 6)
    for r in range(3):
        for c in range(3):
            out[r, c] = io[r][c]
    out[0:3, 3:6] = hx
    out[3:6, 0:3] = -hx
    out[3:6, 3:6] = b.mass * ca.SX.eye(3)
    return out


def aba(chain: Chain, params: Sequence[LinkParams], q: ca.SX, qd: ca.SX, tau: ca.SX, gravity: Vec) -> ca.SX:
    """q̈ = M(q)⁻¹ (τ − C q̇ − G) by the articulated-body algorithm, with 6 × 6 spatial algebra in
    motion order (ω, v). Kept to measure against the unrolled LDLᵀ of the CRBA M (see
    `forward_dynamics_alternatives`); the cheaper graph is shipped."""
    n = len(chain.joints)
    kin = kinematics(chain, q)
    body = regrouped(chain, params)

    def rot(i: int) -> ca.SX:
        """E: joint i's frame to its parent's, as a 3 × 3 SX (columns are the images of the axes)."""
        cols = [kin.to_parent(i, e) for e in ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))]
        return ca.horzcat(*[ca.vertcat(*[ca.SX(x) for x in col]) for col in cols])

    def skew(v: Vec) -> ca.SX:
        s = ca.SX(3, 3)
        s[0, 1], s[0, 2], s[1, 0], s[1, 2], s[2, 0], s[2, 1] = -v[2], v[1], v[2], -v[0], -v[1], v[0]
        return s

    # X_i: parent motion -> child motion, X = [[Eᵀ, 0], [−Eᵀ [t]×, Eᵀ]]
    xs, subspace = [], []
    for i, jt in enumerate(chain.joints):
        et = rot(i).T
        x = ca.SX(6, 6)
        x[0:3, 0:3] = et
        x[3:6, 3:6] = et
        x[3:6, 0:3] = -ca.mtimes(et, skew(kin.offset(i)))
        xs.append(x)
        a = ca.vertcat(*[ca.SX(v) for v in jt.axis])
        subspace.append(ca.vertcat(a, ca.SX.zeros(3)) if jt.kind == "revolute" else ca.vertcat(ca.SX.zeros(3), a))

    def cross_motion(v: ca.SX, m: ca.SX) -> ca.SX:
        w, u = v[0:3], v[3:6]
        return ca.vertcat(ca.cross(w, m[0:3]), ca.cross(u, m[0:3]) + ca.cross(w, m[3:6]))

    def cross_force(v: ca.SX, f: ca.SX) -> ca.SX:
        w, u = v[0:3], v[3:6]
        return ca.vertcat(ca.cross(w, f[0:3]) + ca.cross(u, f[3:6]), ca.cross(w, f[3:6]))

    vel: list[ca.SX] = []
    cor: list[ca.SX] = []
    ia: list[ca.SX] = []
    pa: list[ca.SX] = []
    for i in range(n):
        vj = subspace[i] * qd[i]
        v = vj if i == 0 else ca.mtimes(xs[i], vel[i - 1]) + vj
        vel.append(v)
        cor.append(cross_motion(v, vj) if i > 0 else ca.SX.zeros(6))
        inertia = _spatial_inertia(body[i])
        ia.append(inertia)
        pa.append(cross_force(v, ca.mtimes(inertia, v)))
    zero6 = ca.SX.zeros(6)
    u_: list[ca.SX] = [zero6] * n
    d_: list[ca.SX] = [ca.SX(1.0)] * n
    uu: list[ca.SX] = [ca.SX(0.0)] * n
    for i in reversed(range(n)):
        s = subspace[i]
        u_[i] = ca.mtimes(ia[i], s)
        d_[i] = ca.mtimes(s.T, u_[i])
        uu[i] = tau[i] - ca.mtimes(s.T, pa[i])
        if i > 0:
            ia_art = ia[i] - ca.mtimes(u_[i], u_[i].T) / d_[i]
            pa_art = pa[i] + ca.mtimes(ia_art, cor[i]) + u_[i] * uu[i] / d_[i]
            ia[i - 1] = ia[i - 1] + ca.mtimes(ca.mtimes(xs[i].T, ia_art), xs[i])
            pa[i - 1] = pa[i - 1] + ca.mtimes(xs[i].T, pa_art)
    g = ca.vertcat(ca.SX.zeros(3), *[ca.SX(-x) for x in gravity])  # the base accelerates against gravity
    acc: list[ca.SX] = []
    qdd: list[ca.SX] = []
    for i in range(n):
        a_parent = ca.mtimes(xs[i], g if i == 0 else acc[i - 1]) + cor[i]
        qddi = (uu[i] - ca.mtimes(u_[i].T, a_parent)) / d_[i]
        qdd.append(qddi)
        acc.append(a_parent + subspace[i] * qddi)
    return ca.vertcat(*qdd)


def planar_chain(
    mass: Sequence[Scalar], length: Sequence[Scalar], com: Sequence[Scalar], inertia: Sequence[Scalar]
) -> tuple[Chain, list[LinkParams]]:
    """A planar arm (relative angles) as a spatial chain of z-axis revolute joints: joint i sits at
    the end of link i − 1 along its x axis, link i's centre of mass at (c_i, 0, 0), and the link
    at q = 0 points along the base's x axis. `planar_gravity` gives the gravity vector that
    makes angle 0 point in the arm's reference direction."""
    from .urdf import Joint

    n = len(mass)
    joints = []
    for i in range(n):
        joints.append(
            Joint(
                name=f"joint{i + 1}",
                link=f"link{i + 1}",
                kind="revolute",
                continuous=True,
                axis=(0.0, 0.0, 1.0),
                rotation=((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)),
                translation=(length[i - 1] if i > 0 else 0.0, 0.0, 0.0),  # type: ignore[arg-type]
                mass=0.0,
                com=(0.0, 0.0, 0.0),
                inertia=(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
                lower=None,
                upper=None,
                velocity=None,
                effort=None,
                damping=0.0,
                friction=0.0,
            )
        )
    chain = Chain(
        source="<planar>", base_link="base", tip_link=f"link{n}", joints=tuple(joints), locked=(), snapped=0, sha256=""
    )
    links = [LinkParams(mass[i], (com[i], 0.0, 0.0), (0.0, 0.0, inertia[i], 0.0, 0.0, 0.0)) for i in range(n)]
    return chain, links


def planar_gravity(magnitude: float, reference: str) -> Vec:
    """The base-frame gravity vector of a planar arm whose angle 0 points `reference` (x is angle 0)."""
    g = {"up": (-magnitude, 0.0, 0.0), "down": (magnitude, 0.0, 0.0), "horizontal": (0.0, -magnitude, 0.0)}
    if reference not in g:
        raise ValueError(f"unknown reference direction {reference!r}")
    return g[reference]
