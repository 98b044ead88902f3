"""The kinetic and potential energy of a chain, from body velocities and world positions (for checks)."""

from __future__ import annotations

from collections.abc import Sequence

import casadi as ca

from ..model import Energies
from .algebra import Scalar, Vec, add, cols_times, cross, dot, matvec, mul, scale, total
from .chain import Chain, LinkParams
from .kinematics import kinematics


def energies(chain: Chain, params: Sequence[LinkParams], q: ca.SX, qd: ca.SX, gravity: Vec) -> Energies:
    """T = Σ ½ (m |v|² + 2 v · (ω × m c) + ωᵀ I_o ω) from the body velocities, and V = −Σ g · (m p + R m c)
    from the world positions: independent of the RNEA and CRBA, so the checks can compare.

    Args:
        chain: the serial chain of n joints (chain.py).
        params: per link its inertial parameters in its joint's frame (n), numbers or SX.
        q: joint coordinates (n × 1 SX) [rad or m].
        qd: joint velocities (n × 1 SX) [rad/s or m/s].
        gravity: the gravity vector in the base frame (3) [m/s²].

    Returns:
        the kinetic energy T(q, q̇) and the potential energy V(q) (1 × 1 SX each) [J].
    """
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
        omega_i, vel_i = jt.type.velocity(w, v, qd[i], jt.axis)
        # world pose of frame i: p += R t, R = R · (placement rotation · joint rotation)
        pos = add(pos, cols_times(rot, t))
        rot = [cols_times(rot, kin.to_parent(i, e)) for e in ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))]
        p = params[i]
        h = scale(p.mass, p.com)
        io = p.inertia_about_origin()
        kinetic = total(
            kinetic,
            mul(0.5, mul(p.mass, dot(vel_i, vel_i))),
            dot(vel_i, cross(omega_i, h)),
            mul(0.5, dot(omega_i, matvec(io, omega_i))),
        )
        potential = total(potential, -dot(gravity, add(scale(p.mass, pos), cols_times(rot, h))))
        omega, vel = omega_i, vel_i
    return Energies(kinetic=ca.SX(kinetic), potential=ca.SX(potential))
