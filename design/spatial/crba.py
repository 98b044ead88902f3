"""The composite rigid-body algorithm: the mass matrix M(q).

Each subtree's composite inertia is carried to its parent's frame; column i of M is the
momentum of subtree i under a unit velocity of joint i (its type's `composite_momentum`),
carried back to each earlier joint and projected on it (`project`).
"""

from __future__ import annotations

from collections.abc import Sequence

import casadi as ca

from .algebra import Scalar, Vec, add, parallel, scale, total
from .chain import Chain, LinkParams
from .kinematics import force_to_parent, kinematics
from .regroup import regrouped


def crba(chain: Chain, params: Sequence[LinkParams], q: ca.SX) -> ca.SX:
    """M(q) by the composite rigid-body algorithm.

    Args:
        chain: the serial chain of n joints (chain.py).
        params: per link its inertial parameters in its joint's frame (n), numbers or SX.
        q: joint coordinates (n × 1 SX) [rad or m].

    Returns:
        M(q) (n × n SX, symmetric) [kg m², kg m or kg by the joints' units].
    """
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
        par = parallel(t, hq, mi)
        for r in range(3):
            for c in range(3):  # R I Rᵀ is symmetric: only its upper triangle is computed
                lo, hi = min(r, c), max(r, c)
                rot[i - 1][r][c] = total(rot[i - 1][r][c], rows[lo][hi], par[lo][hi])
        first[i - 1] = add(first[i - 1], add(hq, scale(mi, t)))
        mass[i - 1] = total(mass[i - 1], mi)
    m = ca.SX.zeros(n, n)
    for i, jt in enumerate(chain.joints):
        # the momentum of subtree i under a unit motion of joint i, about i's origin
        ang, lin = jt.type.composite_momentum(jt.axis, mass[i], first[i], rot[i])
        m[i, i] = jt.type.project(jt.axis, (ang, lin))
        for j in reversed(range(i)):
            ang, lin = force_to_parent(kin, j + 1, (ang, lin))  # carry it to joint j's frame
            jj = chain.joints[j]
            m[j, i] = jj.type.project(jj.axis, (ang, lin))
            m[i, j] = m[j, i]
    return m
