"""The Coriolis matrix C(q, q̇) by body-level factorisation (Echeandia and Wensing 2021).

The same Christoffel C as ½ ∂(C q̇)/∂q̇ of the recursive Newton–Euler C q̇, in O(n²) from
composite inertias, their rates and momenta, without automatic differentiation.
"""

from __future__ import annotations

from collections.abc import Sequence

import casadi as ca

from .algebra import (
    Force,
    Inertia,
    Motion,
    Scalar,
    Vec,
    add,
    add_force,
    add_inertia,
    cross,
    dot,
    force_cross,
    motion_cross,
    mul,
    scale,
    total,
)
from .chain import Chain, LinkParams
from .kinematics import force_to_parent, inertia_to_parent, kinematics
from .regroup import regrouped


def inertia_rate(y: Inertia, v: Motion) -> Inertia:
    """v ×* Y − Y v×: the rate of change of an inertia-shaped Y about a fixed point at its frame's
    origin as its frame moves with velocity v = (ω, υ): mass 0, first moment m υ + ω × h, and
    rotational part [ω]× A − A [ω]× − h υᵀ − υ hᵀ + 2 (h · υ) 1, formed entry by entry: the
    diagonal is 2 (([ω]× A)_rr + h_s υ_s + h_t υ_t) over the other two axes s, t, and entry
    (r, c) with t the third axis is ω_t (A_rr − A_cc) + ω_c A_tc − ω_r A_tr − h_r υ_c − υ_r h_c
    (a nominal link's A_rr − A_cc is one constant)."""
    om, up = v
    h, a = y.first, y.rot
    hu = [mul(h[k], up[k]) for k in range(3)]
    rot: list[list[Scalar]] = [[0.0] * 3 for _ in range(3)]
    for r in range(3):
        s_, t = (r + 1) % 3, (r + 2) % 3
        w = total(mul(om[s_], a[t][r]), -mul(om[t], a[s_][r]), hu[s_], hu[t])
        rot[r][r] = mul(2.0, w)
        c = s_
        x = total(
            mul(om[t], total(a[r][r], -a[c][c])),
            mul(om[c], a[t][c]),
            -mul(om[r], a[t][r]),
            -mul(h[r], up[c]),
            -mul(up[r], h[c]),
        )
        rot[r][c] = rot[c][r] = x
    return Inertia(0.0, add(scale(y.mass, up), cross(om, h)), rot)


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
    come from halved link parameters, which a nominal link folds into its constants.

    Args:
        chain: the serial chain of n joints (chain.py).
        params: per link its inertial parameters in its joint's frame (n), numbers or SX.
        q: joint coordinates (n × 1 SX) [rad or m].
        qd: joint velocities (n × 1 SX) [rad/s or m/s].

    Returns:
        C(q, q̇) (n × n SX), with Ṁ − 2C skew-symmetric [kg m²/s for revolute joints].
    """
    n = len(chain.joints)
    kin = kinematics(chain, q)
    zero: Vec = (0.0, 0.0, 0.0)
    subspace: list[Motion] = []
    vel: list[Motion] = []
    omega, up = zero, zero
    for i, jt in enumerate(chain.joints):
        w = kin.to_child(i, omega)
        u = kin.to_child(i, add(up, cross(omega, kin.offset(i))))
        subspace.append(jt.type.subspace(jt.axis))
        omega, up = jt.type.velocity(w, u, qd[i], jt.axis)
        vel.append((omega, up))
    inertia = regrouped(chain, params)
    halves = [
        Inertia(mul(0.5, b.mass), scale(0.5, b.first), [[mul(0.5, x) for x in row] for row in b.rot]) for b in inertia
    ]
    rate = [inertia_rate(y, vel[i]) for i, y in enumerate(halves)]  # ½ İ
    momentum = [y.apply(vel[i]) for i, y in enumerate(halves)]  # ½ p
    for i in reversed(range(1, n)):
        inertia[i - 1] = add_inertia(inertia[i - 1], inertia_to_parent(kin, i, inertia[i]))
        rate[i - 1] = add_inertia(rate[i - 1], inertia_to_parent(kin, i, rate[i]))
        momentum[i - 1] = add_force(momentum[i - 1], force_to_parent(kin, i, momentum[i]))

    def fdot(m: Motion, f: Force) -> Scalar:
        return total(dot(m[0], f[0]), dot(m[1], f[1]))

    d = [motion_cross(vel[j], subspace[j]) for j in range(n)]
    c = ca.SX.zeros(n, n)
    for j in range(n):
        s = subspace[j]
        y, qx = rate[j].apply(s), force_cross(s, momentum[j])  # ½ İ S, ½ S ×* p
        f = add_force(add_force(y, qx), inertia[j].apply(d[j]))
        g = add_force(y, (scale(-1.0, qx[0]), scale(-1.0, qx[1])))
        h = inertia[j].apply(s)
        c[j, j] = fdot(s, f)
        for i in reversed(range(j)):
            f, g, h = (force_to_parent(kin, i + 1, x) for x in (f, g, h))
            c[i, j] = fdot(subspace[i], f)
            c[j, i] = total(fdot(subspace[i], g), fdot(d[i], h))
    return c
