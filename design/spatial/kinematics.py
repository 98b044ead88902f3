"""How vectors, forces and inertias move between each joint's frame and its parent's.

Each joint applies its constant placement (rotation E_i, translation t_i) and then its own motion
(design/spatial/joints.py). The algorithms apply the two to each 3-vector in turn rather than
forming their symbolic product. A placement that is a signed permutation times a turn about the
joint's own axis is folded into the joint's coordinate when the joint's type allows it (fold.py).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import casadi as ca

from .algebra import Force, Inertia, Scalar, Vec, add, cross, matvec, parallel, scale, total
from .chain import Chain
from .fold import placement_angle
from .joints import Rotation


@dataclass
class Kinematics:
    """Per joint: how vectors move between its frame and its parent's, at coordinates q (n × 1 SX)."""

    chain: Chain
    q: ca.SX
    rotations: list[Rotation]  # each joint's own motion's rotation (none for a joint that translates)
    # the constant rotation applied after each joint's motion: its placement's, or the signed
    # permutation left where the placement's turn about the joint's own axis is folded into q
    placements: list[tuple[Vec, Vec, Vec]]

    def to_child(self, i: int, v: Vec) -> Vec:
        """A parent-frame vector in joint i's frame (rotation only)."""
        w = matvec(self.placements[i], v, transpose=True)
        return self.rotations[i].apply(w, inverse=True)

    def to_parent(self, i: int, v: Vec) -> Vec:
        """A joint-i-frame vector in the parent's frame (rotation only)."""
        return matvec(self.placements[i], self.rotations[i].apply(v))

    def sym_to_parent(self, i: int, a: Sequence[Sequence[Scalar]]) -> list[list[Scalar]]:
        """R a Rᵀ for a symmetric 3 × 3 a of joint i's frame (R = placement rotation · joint rotation)."""
        b = self.rotations[i].apply_symmetric([list(row) for row in a])
        e = self.placements[i]
        cols2 = [matvec(e, (b[0][c], b[1][c], b[2][c])) for c in range(3)]  # E b
        rows = [matvec(e, (cols2[0][r], cols2[1][r], cols2[2][r])) for r in range(3)]  # (E b) Eᵀ, row r
        return [[rows[min(r, c)][max(r, c)] for c in range(3)] for r in range(3)]

    def offset(self, i: int) -> Vec:
        """Joint i's origin in the parent's frame [m]."""
        jt = self.chain.joints[i]
        return jt.type.offset(jt.translation, jt.rotation, jt.axis, self.q[i])


def kinematics(chain: Chain, q: ca.SX) -> Kinematics:
    """The frames of `chain` at coordinates q (n × 1 SX, in each joint's unit)."""
    rotations: list[Rotation] = []
    placements: list[tuple[Vec, Vec, Vec]] = []
    for i, jt in enumerate(chain.joints):
        e: tuple[Vec, Vec, Vec] = (jt.rotation[0], jt.rotation[1], jt.rotation[2])
        folded = placement_angle(jt.axis, jt.rotation) if jt.type.folds_turns_about_axis else None
        angle = q[i] if folded is None else q[i] + folded[1]
        rotations.append(jt.type.rotation(jt.axis, angle))
        placements.append(e if folded is None else folded[0])
    return Kinematics(chain, q, rotations, placements)


def force_to_parent(kin: Kinematics, i: int, f: Force) -> Force:
    """A force in joint i's frame, about joint i's origin, in its parent's frame and about its origin."""
    lin = kin.to_parent(i, f[1])
    return (add(kin.to_parent(i, f[0]), cross(kin.offset(i), lin)), lin)


def inertia_to_parent(kin: Kinematics, i: int, y: Inertia) -> Inertia:
    """An inertia-shaped quantity of joint i's frame in its parent's frame, about the parent's origin."""
    t = kin.offset(i)
    hq = kin.to_parent(i, y.first)
    rows = kin.sym_to_parent(i, y.rot)
    par = parallel(t, hq, y.mass)
    rot = [[total(rows[min(r, c)][max(r, c)], par[min(r, c)][max(r, c)]) for c in range(3)] for r in range(3)]
    return Inertia(y.mass, add(hq, scale(y.mass, t)), rot)
