"""The first derivatives of inverse dynamics, ∂τ/∂q and ∂τ/∂q̇, by the recursive algorithm of
Carpentier and Mansard (2018), the one Pinocchio's computeRNEADerivatives runs.

Every motion, force and inertia here is expressed in the base frame, about its origin (the world
frame of the paper): there a joint's motion subspace S_i depends on q only through the joints
before it, ∂S_i/∂q_j = S_j × S_i for j ⪯ i, and its rate is Ṡ_i = v_i × S_i. The forward pass
carries per joint

    v_i = v_{i−1} + S_i q̇_i                 the body's spatial velocity
    Ψ_i = v_{i−1} × S_i (= Ṡ_i)             ∂v_k/∂q_i − S_i × v_k, for every k ⪰ i
    a_i = a_{i−1} + S_i q̈_i + Ψ_i q̇_i       the spatial acceleration, a_{−1} = (0, −g)
    Φ_i = a_{i−1} × S_i + v_{i−1} × Ψ_i     ∂a_k/∂q_i − S_i × a_k − Ψ_i × v_k
    Θ_i = 2 Ψ_i                              ∂a_k/∂q̇_i + v_k × S_i

and per body its inertia Y_k (which turns with every earlier joint, ∂Y_k/∂q_j = S_j ×* Y_k −
Y_k S_j ×), its momentum h_k = Y_k v_k, its force f_k = Y_k a_k + v_k ×* h_k, and the 6 × 6

    B_k Ψ = v_k ×* (Y_k Ψ) − Y_k (v_k × Ψ) + Ψ ×* h_k

that collects how f_k varies with its velocity. Differentiating f_k term by term, the parts in
S_j × (·) sum to the rigid turn S_j ×* f_k of the whole body, and what is left is

    ∂f_k/∂q_j = S_j ×* f_k + Y_k Φ_j + B_k Ψ_j,   ∂f_k/∂q̇_j = Y_k Θ_j + B_k S_j   (j ⪯ k).

The backward pass sums the composites Y_i^c = Σ_{k⪰i} Y_k, B_i^c = Σ B_k and F_i = Σ f_k; with
τ_i = S_iᵀ F_i and ∂S_iᵀ/∂q_j F_i = −S_iᵀ (S_j ×* F_i) for j ⪯ i, the rigid turn cancels there:

    ∂τ_i/∂q_j = (Y_i^c S_i)ᵀ Φ_j + (B_i^cᵀ S_i)ᵀ Ψ_j           for j ⪯ i
              = S_iᵀ (S_j ×* F_j + Y_j^c Φ_j + B_j^c Ψ_j)       for j ≻ i
    ∂τ_i/∂q̇_j = (Y_i^c S_i)ᵀ Θ_j + (B_i^cᵀ S_i)ᵀ S_j           for j ⪯ i
              = S_iᵀ (Y_j^c Θ_j + B_j^c S_j)                    for j ≻ i

(Y_i^c is symmetric as a 6 × 6 matrix, so S_iᵀ Y_i^c = (Y_i^c S_i)ᵀ, the composite momentum CRBA
projects). A torque pairs a motion with a force as ⟨S, f⟩ = ω · n + υ · f.

The links are taken regrouped (regroup.py): the regrouped chain has the same τ(q, q̇, q̈), hence
the same derivatives, from fewer nonzero inertia entries. The frame is the base's rather than each
joint's: the composites of the backward pass are then plain sums with no transport, and each entry
of the result is two six-term products.
"""

from __future__ import annotations

from collections.abc import Sequence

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
from .joints import Prismatic
from .kinematics import kinematics
from .regroup import regrouped

Matrix6 = list[list[Scalar]]  # a 6 × 6 map from a motion (ω, υ) to a force (n, f), by rows


def _flat(x: Motion | Force) -> list[Scalar]:
    return [*x[0], *x[1]]


def _pair(s: Motion, f: Force) -> Scalar:
    """⟨s, f⟩ = ω · n + υ · f: the power of the force f on the motion s."""
    return total(dot(s[0], f[0]), dot(s[1], f[1]))


def _unit_motions() -> list[Motion]:
    out: list[Motion] = []
    for c in range(6):
        e = [0.0] * 6
        e[c] = 1.0
        out.append(((e[0], e[1], e[2]), (e[3], e[4], e[5])))
    return out


def _velocity_map(y: Inertia, v: Motion, h: Force) -> Matrix6:
    """B = v ×* Y − Y v × + (· ×* h) as a 6 × 6 matrix, column c its action on the unit motion e_c
    (the helpers skip the products by the unit's zeros and one)."""
    cols = []
    for e in _unit_motions():
        col = add_force(add_force(force_cross(v, y.apply(e)), _neg(y.apply(motion_cross(v, e)))), force_cross(e, h))
        cols.append(_flat(col))
    return [[cols[c][r] for c in range(6)] for r in range(6)]


def _neg(f: Force) -> Force:
    return (scale(-1.0, f[0]), scale(-1.0, f[1]))


def _apply(b: Matrix6, s: Motion) -> Force:
    x = _flat(s)
    out = [total(*(mul(b[r][c], x[c]) for c in range(6))) for r in range(6)]
    return (out[0], out[1], out[2]), (out[3], out[4], out[5])


def _apply_transposed(b: Matrix6, s: Motion) -> Force:
    """Bᵀ s, as the force-shaped row vector sᵀ B."""
    x = _flat(s)
    out = [total(*(mul(b[r][c], x[r]) for r in range(6))) for c in range(6)]
    return (out[0], out[1], out[2]), (out[3], out[4], out[5])


def _add6(a: Matrix6, b: Matrix6) -> Matrix6:
    return [[total(a[r][c], b[r][c]) for c in range(6)] for r in range(6)]


def rnea_derivatives(
    chain: Chain, params: Sequence[LinkParams], q: ca.SX, qd: ca.SX, qdd: ca.SX, gravity: Vec
) -> tuple[ca.SX, ca.SX]:
    """∂τ/∂q and ∂τ/∂q̇ of τ = ID(q, q̇, q̈) (rnea.py) by the recursive derivative algorithm.

    Args:
        chain: the serial chain of n joints (chain.py).
        params: per link its inertial parameters in its joint's frame (n), numbers or SX.
        q: joint coordinates (n × 1 SX) [rad or m].
        qd: joint velocities (n × 1) [rad/s or m/s].
        qdd: joint accelerations (n × 1) [rad/s² or m/s²].
        gravity: the gravity vector in the base frame (3) [m/s²].

    Returns:
        (∂τ/∂q, ∂τ/∂q̇), each n × n SX, row i joint i's torque or force; ∂τ/∂q̇ does not depend on q̈.
    """
    n = len(chain.joints)
    kin = kinematics(chain, q)
    body = regrouped(chain, params)
    # the base frame's quantities of the previous joint: its rotation (by columns), origin,
    # velocity and acceleration (gravity as the base accelerating upwards)
    rot: list[Vec] = [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]
    origin: Vec = ZERO
    v: Motion = (ZERO, ZERO)
    a: Motion = (ZERO, scale(-1.0, gravity))
    s_: list[Motion] = []
    psi: list[Motion] = []
    phi: list[Motion] = []
    theta: list[Motion] = []
    inertias: list[Inertia] = []
    maps: list[Matrix6] = []
    forces: list[Force] = []
    for i, jt in enumerate(chain.joints):
        origin = add(origin, cols_times(rot, kin.offset(i)))
        rot = [cols_times(rot, kin.to_parent(i, e)) for e in ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))]
        axis = cols_times(rot, jt.axis)
        # S_i: a translation along the axis, or a turn about the axis through the joint's origin
        # (whose base-origin velocity is p × ω)
        s: Motion = (ZERO, axis) if isinstance(jt.type, Prismatic) else (axis, cross(origin, axis))
        ps = motion_cross(v, s)  # Ψ_i = v_{i−1} × S_i
        ph = _add_motion(motion_cross(a, s), motion_cross(v, ps))  # Φ_i
        v = _add_motion(v, _scale_motion(qd[i], s))
        a = _add_motion(_add_motion(a, _scale_motion(qdd[i], s)), _scale_motion(qd[i], ps))
        rows = [(rot[0][r], rot[1][r], rot[2][r]) for r in range(3)]
        y = placed(rows, origin, body[i])
        h = y.apply(v)
        f = add_force(y.apply(a), force_cross(v, h))
        s_.append(s)
        psi.append(ps)
        phi.append(ph)
        theta.append(_scale_motion(2.0, ps))
        inertias.append(y)
        maps.append(_velocity_map(y, v, h))
        forces.append(f)
    # composites, from the tip
    yc: list[Inertia] = list(inertias)
    bc: list[Matrix6] = list(maps)
    fc: list[Force] = list(forces)
    for i in reversed(range(n - 1)):
        yc[i] = add_inertia(yc[i], yc[i + 1])
        bc[i] = _add6(bc[i], bc[i + 1])
        fc[i] = add_force(fc[i], fc[i + 1])
    dq = ca.SX.zeros(n, n)
    dqd = ca.SX.zeros(n, n)
    for i in range(n):
        ys = yc[i].apply(s_[i])  # (Y_i^c S_i)ᵀ
        bs = _apply_transposed(bc[i], s_[i])  # (B_i^cᵀ S_i)ᵀ
        for j in range(i + 1):
            dq[i, j] = total(_pair(phi[j], ys), _pair(psi[j], bs))
            dqd[i, j] = total(_pair(theta[j], ys), _pair(s_[j], bs))
    for j in range(1, n):
        kq = add_force(add_force(force_cross(s_[j], fc[j]), yc[j].apply(phi[j])), _apply(bc[j], psi[j]))
        kqd = add_force(yc[j].apply(theta[j]), _apply(bc[j], s_[j]))
        for i in range(j):
            dq[i, j] = _pair(s_[i], kq)
            dqd[i, j] = _pair(s_[i], kqd)
    return dq, dqd


def _add_motion(x: Motion, y: Motion) -> Motion:
    return add(x[0], y[0]), add(x[1], y[1])


def _scale_motion(c: Scalar, x: Motion) -> Motion:
    return scale(c, x[0]), scale(c, x[1])
