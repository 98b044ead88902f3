"""Recursive Newton–Euler: inverse dynamics τ = ID(q, q̇, q̈), and from it C(q, q̇) q̇ and G(q).

    C(q, q̇) q̇ = ID(q, q̇, 0) at g = 0,   G(q) = ID(q, 0, 0)

and C(q, q̇) = ½ ∂(C q̇)/∂q̇: C q̇ is a quadratic form in q̇ whose Christoffel symbols are symmetric,
so its Jacobian is 2C, and Ṁ − 2C is skew-symmetric (design/functions.py measures that C against
coriolis.py's).

A forward pass carries each body's ω, α and origin acceleration out from the base (each joint's
type gives its step, `accelerations`); a backward pass sums the bodies' forces (body.py) back to
the base and projects them on each joint (`project`).
"""

from __future__ import annotations

from collections.abc import Sequence

import casadi as ca

from .algebra import Scalar, Vec, add, matvec, scale
from .body import link_force, spin
from .chain import Chain, LinkParams
from .kinematics import force_to_parent, kinematics
from .regroup import regrouped


def rnea(
    chain: Chain, params: Sequence[LinkParams], q: ca.SX, qd: ca.SX | None, qdd: ca.SX | None, gravity: Vec
) -> ca.SX:
    """τ = M(q) q̈ + C(q, q̇) q̇ + G(q) by recursive Newton–Euler.

    Args:
        chain: the serial chain of n joints (chain.py).
        params: per link its inertial parameters in its joint's frame (n), numbers or SX.
        q: joint coordinates (n × 1 SX) [rad or m, each joint's unit].
        qd: joint velocities (n × 1) [rad/s or m/s]; None means zero.
        qdd: joint accelerations (n × 1) [rad/s² or m/s²]; None means zero.
        gravity: the gravity vector in the base frame (3) [m/s²].

    Returns:
        τ (n × 1 SX): joint torques [N m] and forces [N].
    """
    n = len(chain.joints)
    kin = kinematics(chain, q)
    body = regrouped(chain, params, pseudo=True)
    zero: Vec = (0.0, 0.0, 0.0)
    omega, alpha = zero, zero
    acc: Vec = scale(-1.0, gravity)  # the base accelerates upwards instead of gravity pulling down
    u = spin(zero, zero)
    forces: list[tuple[Vec, Vec]] = []
    for i, jt in enumerate(chain.joints):
        a_at = add(acc, matvec(u, jt.translation))  # + α × t + ω × (ω × t)
        w, al, ac = kin.to_child(i, omega), kin.to_child(i, alpha), kin.to_child(i, a_at)
        qdi = qd[i] if qd is not None else 0.0
        qddi = qdd[i] if qdd is not None else 0.0
        omega_i, alpha_i, acc_i = jt.type.accelerations(w, al, ac, q[i], qdi, qddi, jt.axis)
        f, nn, u = link_force(body[i], omega_i, alpha_i, acc_i)
        forces.append((f, nn))
        omega, alpha, acc = omega_i, alpha_i, acc_i
    tau: list[Scalar] = [0.0] * n
    f_child: Vec | None = None
    n_child: Vec = zero
    for i in reversed(range(n)):
        f, nn = forces[i]
        if f_child is not None:
            # the child's moment and force, moved to this frame and about this joint's origin
            nc, fc = force_to_parent(kin, i + 1, (n_child, f_child))
            f, nn = add(f, fc), add(nn, nc)
        jt = chain.joints[i]
        tau[i] = jt.type.project(jt.axis, (nn, f))
        f_child, n_child = f, nn
    return ca.vertcat(*[ca.SX(x) for x in tau])
