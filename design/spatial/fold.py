"""Folding constant turns about a joint's axis into its coordinate.

A placement rotation that is a signed permutation times a turn about the joint's own axis costs
nothing once the turn is added to the joint's angle (`placement_angle`, used by `kinematics`);
and for numeric links the last joint's frame may be turned so that the last link's first moment
has one in-plane component (`turn_tip`). Both apply to the joint types whose
`folds_turns_about_axis` is set.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

import numpy as np

from .algebra import Vec, axis_index
from .chain import Chain, LinkParams


def placement_angle(axis: Vec, e: Sequence[Sequence[float]]) -> tuple[tuple[Vec, Vec, Vec], float] | None:
    """(P, θ₀) when the placement rotation is e = P R_k(θ₀), θ₀ ≠ 0, for the joint's axis a = ±e_k
    and a P whose entries are exactly 0 or ±1 (the identity when e turns about the joint's own
    axis) or a P that turns about one axis e_r ⟂ P e_k only (P e_r = e_r, the Rot_x(α) of a
    modified Denavit–Hartenberg placement, design/spatial/mdh.py), None otherwise. Then
    e R_a(q) = P R_a(q ± θ₀) (rotations about one axis commute), and the joint's sine and cosine
    of q ± θ₀ replace applying e's fractional entries to every vector that crosses the joint:
    the UR5's shoulder and wrist placements, (0, π/2 − 4.9e-12, 0) about their y axes, each cost
    four products per vector otherwise."""
    k = axis_index(axis)
    if k is None or all(float(x) in (0.0, 1.0, -1.0) for row in e for x in row):
        return None
    i, j = (k + 1) % 3, (k + 2) % 3

    def col(c: int) -> list[float]:
        return [float(e[r][c]) for r in range(3)]

    pk = col(k)
    ci, cj = col(i), col(j)
    permutation = sorted(abs(x) for x in pk) == [0.0, 0.0, 1.0]
    zeros = [x for x in range(3) if pk[x] == 0.0]
    if not permutation and len(zeros) != 1:
        return None
    # P e_i: e_i itself when P can be the identity, else the first axis orthogonal to P e_k
    r = i if pk[k] == 1.0 else zeros[0]
    pi = [1.0 if x == r else 0.0 for x in range(3)]
    pj = [pk[(x + 1) % 3] * pi[(x + 2) % 3] - pk[(x + 2) % 3] * pi[(x + 1) % 3] for x in range(3)]  # P e_k × P e_i
    if permutation:
        c = sum(a * b for a, b in zip(ci, pi, strict=True))
        s = sum(a * b for a, b in zip(ci, pj, strict=True))
        tol = 4e-16
    else:
        # P turns about e_r only (P e_r = e_r): c = (e e_i)_r and s = −(e e_j)_r exactly, as
        # design/spatial/mdh.py builds Rot_x(α) Rot_z(θ₀); a turn by a multiple of π/2 is left
        # in e, which costs what P does
        c, s = ci[r], -cj[r]
        tol = 1e-15
        if c in (0.0, 1.0, -1.0) and s in (0.0, 1.0, -1.0):
            return None
    exact = all(ci[x] == c * pi[x] + s * pj[x] and cj[x] == -s * pi[x] + c * pj[x] for x in range(3))
    if not exact or abs(c * c + s * s - 1.0) > tol or (c == 1.0 and s == 0.0):
        return None
    cols = {k: pk, i: pi, j: pj}
    p = tuple((cols[0][x], cols[1][x], cols[2][x]) for x in range(3))
    return p, math.atan2(s, c) * (1.0 if float(axis[k]) > 0 else -1.0)  # type: ignore[return-value]


def turn_tip(chain: Chain, params: Sequence[LinkParams]) -> tuple[Chain, list[LinkParams]]:
    """The same arm with the last joint's frame turned about its axis (numeric parameters): by the
    angle φ that lays the last link's first moment in the joint's plane along one axis, so that
    its other in-plane component is an exact 0 that every algorithm skips. The turn is a constant
    R_k(φ) after the placement, which `kinematics` folds into the joint angle (see
    `placement_angle`); nothing downstream of the last link sees its frame."""
    jt = chain.joints[-1]
    k = axis_index(jt.axis)
    p = params[-1]
    if (
        not jt.type.folds_turns_about_axis
        or k is None
        or not all(isinstance(x, float) for x in (p.mass, *p.com, *p.inertia))
    ):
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
    if placement_angle(jt.axis, e.tolist()) is None:
        return chain, list(params)
    turned = LinkParams(
        float(p.mass),
        (float(c2[0]), float(c2[1]), float(c2[2])),
        (tensor[0, 0], tensor[1, 1], tensor[2, 2], tensor[0, 1], tensor[0, 2], tensor[1, 2]),
    )
    joint = dataclasses.replace(jt, rotation=tuple((float(r[0]), float(r[1]), float(r[2])) for r in e))
    return dataclasses.replace(chain, joints=(*chain.joints[:-1], joint)), [*params[:-1], turned]
