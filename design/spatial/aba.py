"""The articulated-body algorithm: forward dynamics q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − G(q)).

Written with 6 × 6 spatial algebra in motion order (ω, v); each joint's motion subspace comes
from its type (`subspace`).
"""

from __future__ import annotations

from collections.abc import Sequence

import casadi as ca

from .algebra import Inertia, Scalar, Vec
from .chain import Chain, LinkParams
from .kinematics import kinematics
from .regroup import regrouped


def _spatial_inertia(b: Inertia) -> ca.SX:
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


def aba(
    chain: Chain,
    params: Sequence[LinkParams],
    q: ca.SX,
    qd: ca.SX,
    tau: ca.SX,
    gravity: Vec,
    armature: Sequence[Scalar] | None = None,
) -> ca.SX:
    """q̈ = M(q)⁻¹ (τ − C q̇ − G) by the articulated-body algorithm, with 6 × 6 spatial algebra in
    motion order (ω, v). Kept to measure against the unrolled LDLᵀ of the CRBA M (see
    `forward_dynamics` alternatives in design/functions.py); the cheaper graph is shipped.

    Args:
        chain: the serial chain of n joints (chain.py).
        params: per link its inertial parameters in its joint's frame (n), numbers or SX.
        q: joint coordinates (n × 1 SX) [rad or m].
        qd: joint velocities (n × 1 SX) [rad/s or m/s].
        tau: joint torques and forces (n × 1 SX) [N m or N].
        gravity: the gravity vector in the base frame (3) [m/s²].
        armature: per joint the reflected rotor inertia added to M's diagonal (n) [kg m² or kg],
            numbers or SX; it joins each joint's articulated inertia D_i = Sᵀ I^A S, as in Pinocchio.

    Returns:
        q̈ (n × 1 SX) [rad/s² or m/s²].
    """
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
        ang, lin = jt.type.subspace(jt.axis)
        subspace.append(ca.vertcat(*[ca.SX(v) for v in (*ang, *lin)]))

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
        if armature is not None and not (isinstance(armature[i], (int, float)) and armature[i] == 0.0):
            d_[i] = d_[i] + armature[i]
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
