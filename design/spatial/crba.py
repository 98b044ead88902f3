"""The composite rigid-body algorithm: the mass matrix M(q).

Each subtree's composite inertia is carried to its parent's frame; column i of M is the
momentum of subtree i under a unit velocity of joint i (its type's `composite_momentum`),
carried back to each earlier joint and projected on it (`project`).
"""

from __future__ import annotations

from collections.abc import Sequence

import casadi as ca

from .algebra import add_inertia
from .chain import Chain, LinkParams
from .kinematics import force_to_parent, inertia_to_parent, kinematics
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
    # composite inertia of the subtree at joint i, in joint i's frame, built as the derivative
    # algorithm (rnea_derivatives.py) builds its composites, so that a function holding both
    # computes them, and the momenta carried below, once after CSE
    yc = regrouped(chain, params)
    for i in reversed(range(1, n)):
        # move the subtree of i into i − 1's frame and add it
        yc[i - 1] = add_inertia(yc[i - 1], inertia_to_parent(kin, i, yc[i]))
    m = ca.SX.zeros(n, n)
    for i, jt in enumerate(chain.joints):
        # the momentum of subtree i under a unit motion of joint i, about i's origin
        ang, lin = jt.type.composite_momentum(jt.axis, yc[i].mass, yc[i].first, yc[i].rot)
        m[i, i] = jt.type.project(jt.axis, (ang, lin))
        for j in reversed(range(i)):
            ang, lin = force_to_parent(kin, j + 1, (ang, lin))  # carry it to joint j's frame
            jj = chain.joints[j]
            m[j, i] = jj.type.project(jj.axis, (ang, lin))
            m[i, j] = m[j, i]
    return m
