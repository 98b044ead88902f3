"""The first derivatives of inverse dynamics, ∂τ/∂q and ∂τ/∂q̇, by the recursive algorithm of
Carpentier and Mansard (2018), the one Pinocchio's computeRNEADerivatives runs.

The algorithm is stated in one frame fixed to the base (the paper's world frame): there a
joint's motion subspace S_i depends on q only through the joints before it, ∂S_i/∂q_j = S_j × S_i
for j ⪯ i, and its rate is Ṡ_i = v_i × S_i. The forward pass carries per joint

    v_i = v_{i−1} + S_i q̇_i                 the body's spatial velocity
    Ψ_i = v_{i−1} × S_i (= Ṡ_i)             ∂v_k/∂q_i − S_i × v_k, for every k ⪰ i
    a_i = a_{i−1} + S_i q̈_i + Ψ_i q̇_i       the spatial acceleration, a_{−1} = (0, −g)
    Φ_i = a_{i−1} × S_i + v_{i−1} × Ψ_i     ∂a_k/∂q_i − S_i × a_k − Ψ_i × v_k
    Θ_i = 2 Ψ_i                              ∂a_k/∂q̇_i + v_k × S_i

and per body its inertia Y_k (which turns with every earlier joint, ∂Y_k/∂q_j = S_j ×* Y_k −
Y_k S_j ×), its momentum h_k = Y_k v_k, its force f_k = Y_k a_k + v_k ×* h_k, and the 6 × 6

    B_k x = v_k ×* (Y_k x) − Y_k (v_k × x) + x ×* h_k = Ẏ_k x + x ×* h_k

that collects how f_k varies with its velocity (Ẏ_k = v_k ×* Y_k − Y_k v_k ×, the rate of the
inertia as the body moves, is inertia-shaped: coriolis.py's `inertia_rate`). Differentiating f_k
term by term, the parts in S_j × (·) sum to the rigid turn S_j ×* f_k of the whole body, and
what is left is

    ∂f_k/∂q_j = S_j ×* f_k + Y_k Φ_j + B_k Ψ_j,   ∂f_k/∂q̇_j = Y_k Θ_j + B_k S_j   (j ⪯ k).

The backward pass sums the composites Y_i^c = Σ_{k⪰i} Y_k, Ẏ_i^c = Σ Ẏ_k, H_i = Σ h_k and
F_i = Σ f_k, so that B_i^c = Σ B_k is Ẏ_i^c + (· ×* H_i). With τ_i = S_iᵀ F_i and
∂S_iᵀ/∂q_j F_i = −S_iᵀ (S_j ×* F_i) for j ⪯ i, the rigid turn cancels there:

    ∂τ_i/∂q_j = ⟨Φ_j, P_i⟩ + ⟨Ψ_j, Q_i⟩,   ∂τ_i/∂q̇_j = ⟨Θ_j, P_i⟩ + ⟨S_j, Q_i⟩     for j ⪯ i
    ∂τ_j/∂q_i = ⟨S_j, K_i⟩,                ∂τ_j/∂q̇_i = ⟨S_j, L_i⟩                for j ≺ i

with the four forces of joint i

    P_i = Y_i^c S_i                     (Y_i^c is symmetric: S_iᵀ Y_i^c = P_iᵀ, CRBA's momentum)
    Q_i = B_i^cᵀ S_i = Ẏ_i^c S_i − S_i ×* H_i   (· ×* H is skew as a 6 × 6 matrix)
    K_i = S_i ×* F_i + Y_i^c Φ_i + B_i^c Ψ_i
    L_i = Y_i^c Θ_i + B_i^c S_i

and ⟨x, f⟩ = ω · n + υ · f the power of a force on a motion, which no change of frame alters.

So the algorithm may run in any frames, each quantity of joint i in joint i's own frame (`frame
= "joint"`, the default) or everything in the base frame (`"base"`, the paper's form). In joint
frames S_i is the constant axis, the links' inertias are their constant regrouped ones (regroup.py:
the regrouped chain has the same τ(q, q̇, q̈), hence the same derivatives), and the forward pass
is the recursive Newton–Euler one; the composites are carried to the parent's frame as CRBA
carries them, and P_i, Q_i, K_i, L_i are carried back joint by joint to pair with each earlier
joint's motions. In the base frame the composites are plain sums and nothing is carried, but
every inertia and subspace is turned into the base frame first. Which is cheaper after CSE
depends on the arm (three carried forces per pair of joints against those turns):
design/functions.py measures both.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal

import casadi as ca

from .algebra import (
    ZERO,
    Force,
    Inertia,
    Motion,
    Scalar,
    Vec,
    add,
    add_force,
    add_inertia,
    cols_times,
    cross,
    dot,
    force_cross,
    motion_cross,
    mul,
    placed,
    scale,
    total,
)
from .chain import Chain, LinkParams
from .coriolis import inertia_rate
from .kinematics import Kinematics, force_to_parent, inertia_to_parent, kinematics
from .regroup import regrouped


def _pair(s: Motion, f: Force) -> Scalar:
    """⟨s, f⟩ = ω · n + υ · f: the power of the force f on the motion s."""
    return total(dot(s[0], f[0]), dot(s[1], f[1]))


def _velocity_map(rate: Inertia, momentum: Force, x: Motion, transposed: bool = False) -> Force:
    """B x, or Bᵀ x, for B = Ẏ + (· ×* h) of a rate Ẏ (symmetric) and momentum h: (· ×* h) is
    skew as a 6 × 6 matrix, so Bᵀ x = Ẏ x − x ×* h."""
    turn = force_cross(x, momentum)
    return add_force(rate.apply(x), _neg(turn) if transposed else turn)


def _neg(f: Force) -> Force:
    return (scale(-1.0, f[0]), scale(-1.0, f[1]))


def _add_motion(x: Motion, y: Motion) -> Motion:
    return add(x[0], y[0]), add(x[1], y[1])


def _scale_motion(c: Scalar, x: Motion) -> Motion:
    return scale(c, x[0]), scale(c, x[1])


Frame = Literal["joint", "base"]


def rnea_derivatives(
    chain: Chain,
    params: Sequence[LinkParams],
    q: ca.SX,
    qd: ca.SX,
    qdd: ca.SX,
    gravity: Vec,
    frame: Frame = "joint",
) -> tuple[ca.SX, ca.SX]:
    """∂τ/∂q and ∂τ/∂q̇ of τ = ID(q, q̇, q̈) (rnea.py) by the recursive derivative algorithm.

    Args:
        chain: the serial chain of n joints (chain.py).
        params: per link its inertial parameters in its joint's frame (n), numbers or SX.
        q: joint coordinates (n × 1 SX) [rad or m].
        qd: joint velocities (n × 1) [rad/s or m/s].
        qdd: joint accelerations (n × 1) [rad/s² or m/s²].
        gravity: the gravity vector in the base frame (3) [m/s²].
        frame: "joint" to express each joint's quantities in its own frame, "base" for all in the
            base frame (the same derivatives; a different graph).

    Returns:
        (∂τ/∂q, ∂τ/∂q̇), each n × n SX, row i joint i's torque or force; ∂τ/∂q̇ does not depend on q̈.
    """
    n = len(chain.joints)
    kin = kinematics(chain, q)
    body = regrouped(chain, params)
    joint = frame == "joint"
    # the previous joint's velocity and acceleration (gravity as the base accelerating upwards),
    # and for the base frame its rotation (by columns) and origin
    v: Motion = (ZERO, ZERO)
    a: Motion = (ZERO, scale(-1.0, gravity))
    rot: list[Vec] = [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]
    origin: Vec = ZERO
    s_: list[Motion] = []
    psi: list[Motion] = []
    phi: list[Motion] = []
    inertias: list[Inertia] = []
    rates: list[Inertia] = []
    momenta: list[Force] = []
    forces: list[Force] = []
    for i, jt in enumerate(chain.joints):
        if joint:
            v, a = _to_child(kin, i, v), _to_child(kin, i, a)
            s = jt.type.subspace(jt.axis)
            y = body[i]
        else:
            origin = add(origin, cols_times(rot, kin.offset(i)))
            rot = [cols_times(rot, kin.to_parent(i, e)) for e in ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))]
            # the joint's subspace turned into the base frame and moved to its origin (υ + p × ω)
            om, up = jt.type.subspace(jt.axis)
            turned = cols_times(rot, om)
            s = (turned, add(cols_times(rot, up), cross(origin, turned)))
            y = placed([(rot[0][r], rot[1][r], rot[2][r]) for r in range(3)], origin, body[i])
        ps = motion_cross(v, s)  # Ψ_i = v_{i−1} × S_i
        ph = _add_motion(motion_cross(a, s), motion_cross(v, ps))  # Φ_i
        v = _add_motion(v, _scale_motion(qd[i], s))
        a = _add_motion(_add_motion(a, _scale_motion(qdd[i], s)), _scale_motion(qd[i], ps))
        h = y.apply(v)
        s_.append(s)
        psi.append(ps)
        phi.append(ph)
        inertias.append(y)
        rates.append(inertia_rate(y, v))
        momenta.append(h)
        forces.append(add_force(y.apply(a), force_cross(v, h)))
    # the composites, from the tip, each in joint i's frame (or the base's)
    yc, rc, hc, fc = list(inertias), list(rates), list(momenta), list(forces)
    for i in reversed(range(n - 1)):
        yc[i] = add_inertia(yc[i], inertia_to_parent(kin, i + 1, yc[i + 1]) if joint else yc[i + 1])
        rc[i] = add_inertia(rc[i], inertia_to_parent(kin, i + 1, rc[i + 1]) if joint else rc[i + 1])
        hc[i] = add_force(hc[i], force_to_parent(kin, i + 1, hc[i + 1]) if joint else hc[i + 1])
        fc[i] = add_force(fc[i], force_to_parent(kin, i + 1, fc[i + 1]) if joint else fc[i + 1])
    dq = ca.SX.zeros(n, n)
    dqd = ca.SX.zeros(n, n)
    for i in range(n):
        s, ps, ph = s_[i], psi[i], phi[i]
        p = yc[i].apply(s)
        qq = _velocity_map(rc[i], hc[i], s, transposed=True)
        k = add_force(add_force(force_cross(s, fc[i]), yc[i].apply(ph)), _velocity_map(rc[i], hc[i], ps))
        ell = add_force(yc[i].apply(_scale_motion(2.0, ps)), _velocity_map(rc[i], hc[i], s))
        dq[i, i] = total(_pair(ph, p), _pair(ps, qq))
        dqd[i, i] = total(mul(2.0, _pair(ps, p)), _pair(s, qq))
        for j in reversed(range(i)):
            if joint:  # carried back to joint j's frame
                p, qq, k, ell = (force_to_parent(kin, j + 1, x) for x in (p, qq, k, ell))
            dq[i, j] = total(_pair(phi[j], p), _pair(psi[j], qq))
            dqd[i, j] = total(mul(2.0, _pair(psi[j], p)), _pair(s_[j], qq))
            dq[j, i] = _pair(s_[j], k)
            dqd[j, i] = _pair(s_[j], ell)
    return dq, dqd


def _to_child(kin: Kinematics, i: int, x: Motion) -> Motion:
    """A motion of the parent's frame (about its origin) in joint i's frame, about its origin."""
    om, up = x
    return kin.to_child(i, om), kin.to_child(i, add(up, cross(om, kin.offset(i))))
