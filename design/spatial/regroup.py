"""Regrouping: each link's inertia with the part its joint's motion leaves unchanged handed to the parent.

The same dynamics from links with no mass and fewer nonzero inertia entries, which the
recursions' products then skip. Which joints allow it is their type's `regroups_about_axis`
(revolute) and `regroups_rotation` (prismatic).
"""

from __future__ import annotations

from collections.abc import Sequence

from .algebra import Inertia, Scalar, add_inertia, axis_index, mul, placed, scale, total
from .body import link_force_cost
from .chain import Chain, LinkParams

ZERO = (0.0, 0.0, 0.0)


def regrouped(chain: Chain, params: Sequence[LinkParams], pseudo: bool = False) -> list[Inertia]:
    """Each link's spatial inertia about its joint frame's origin (n), with the part that does not
    move with its joint handed to the parent link (the grouping of Khalil and Kleinfinger).

    About an axis-aligned revolute joint k, the part (m, h_k e_k, a (1 − e_k e_kᵀ)) of the link's
    inertia (m, h, A), for any a, is unchanged by the joint's rotation and has no moment of
    inertia about the axis: attached to the parent instead, at the joint's constant placement, it
    moves exactly as before and exerts no torque on the joint, so every joint torque, M, C and G,
    and the energies are the same. What stays is (0, h − h_k e_k, A − a (1 − e_k e_kᵀ)): no mass
    and no first moment along the axis, which the recursions then skip. a = A_ss for the next axis
    s leaves A_ss = 0; with `pseudo`, for the links where `turning_moment` is then cheaper, a = J_kk =
    ½ (A_ss + A_tt − A_kk) leaves the pseudo-inertia's J_kk = 0 instead. The first joint's part
    moves onto the fixed base and drops out.

    A prismatic joint only translates its link, and the rotational part (0, 0, A) of the link's
    inertia, with no mass and no first moment, is the same about every point: attached to the
    parent at the joint's placement, it turns exactly as before and exerts no force along the axis.
    The link keeps (m, h, 0). Unaligned revolute joints keep their links whole."""
    body = [Inertia(p.mass, scale(p.mass, p.com), p.inertia_about_origin()) for p in params]
    for i in reversed(range(len(chain.joints))):
        jt = chain.joints[i]
        if jt.type.regroups_rotation:
            b = body[i]
            body[i] = Inertia(b.mass, b.first, [[0.0] * 3 for _ in range(3)])
            if i > 0:
                body[i - 1] = add_inertia(body[i - 1], placed(jt.rotation, jt.translation, Inertia(0.0, ZERO, b.rot)))
            continue
        k = axis_index(jt.axis)
        if not jt.type.regroups_about_axis or k is None:
            continue
        b = body[i]
        s_, t_ = (k + 1) % 3, (k + 2) % 3
        options = []
        for use_j in (False, True) if pseudo else (False,):
            a = mul(0.5, total(b.rot[s_][s_], b.rot[t_][t_], -b.rot[k][k])) if use_j else b.rot[s_][s_]
            kept_first = list(b.first)
            kept_first[k] = 0.0
            kept_rot = [list(row) for row in b.rot]
            kept_rot[s_][s_] = total(b.rot[s_][s_], -a) if use_j else 0.0
            kept_rot[t_][t_] = total(b.rot[t_][t_], -a)
            kept = Inertia(0.0, (kept_first[0], kept_first[1], kept_first[2]), kept_rot, k if use_j else None)
            options.append((a, kept))
        a, body[i] = min(options, key=lambda o: link_force_cost(o[1])) if pseudo else options[0]
        if i > 0:
            moved_first: list[Scalar] = [0.0, 0.0, 0.0]
            moved_first[k] = b.first[k]
            moved_rot: list[list[Scalar]] = [[0.0] * 3 for _ in range(3)]
            moved_rot[s_][s_] = moved_rot[t_][t_] = a
            moved = Inertia(b.mass, (moved_first[0], moved_first[1], moved_first[2]), moved_rot)
            body[i - 1] = add_inertia(body[i - 1], placed(jt.rotation, jt.translation, moved))
    return body
