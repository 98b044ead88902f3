"""Joint types: one class per kind of joint, listed once in `JOINT_TYPES`.

The recursive algorithms never ask which kind a joint is: they ask its type (as Pinocchio's
algorithms visit a `JointModel`) for

    rotation(axis, q)             the rotation R(q) of its child frame [q: rad or m]
    offset(t, E, axis, q)         its origin in the parent's frame [m]
    subspace(axis)                its motion subspace S: the spatial motion per unit velocity
    velocity(ω, υ, q̇, axis)      the child's velocity (ω, υ) + S q̇
    accelerations(...)            the child's ω, α and origin acceleration (recursive Newton–Euler)
    project(axis, f)              Sᵀ f: the generalised force a spatial force exerts on the joint
    composite_momentum(...)       I S: the momentum of a composite inertia under a unit joint velocity

and for the properties the optimisations of design/spatial/ rely on (`folds_turns_about_axis`,
`regroups_about_axis`), its units, its IR kind and the URDF / Pinocchio joint models it is read
from. A new kind of joint is one class here, one entry in `JOINT_TYPES` and the IR's kind enum
in codegen. Each method builds its expressions in a fixed order: the generated code (and its
bytes) follows from it.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Iterable, Mapping, Sequence
from typing import ClassVar

import casadi as ca

from .algebra import ZERO, Force, Motion, Scalar, Vec, add, axis_index, cross, dot, matvec, mul, scale, total


class Rotation(ABC):
    """A joint's rotation R of its child frame into the joint frame, applied to vectors."""

    @abstractmethod
    def apply(self, v: Vec, inverse: bool = False) -> Vec:
        """R v, or Rᵀ v with `inverse`."""

    @abstractmethod
    def apply_symmetric(self, a: list[list[Scalar]]) -> list[list[Scalar]]:
        """R a Rᵀ for a symmetric 3 × 3 a (a may be returned as it is)."""


class Fixed(Rotation):
    """No rotation: a joint that only translates."""

    def apply(self, v: Vec, inverse: bool = False) -> Vec:
        return v

    def apply_symmetric(self, a: list[list[Scalar]]) -> list[list[Scalar]]:
        return a


class AxisRotation(Rotation):
    """The rotation by angle q about a unit axis, given by s = sin q and c = cos q."""

    def __init__(self, axis: Vec, s: ca.SX, c: ca.SX):
        self.axis, self.s, self.c = axis, s, c
        self.k = axis_index(axis)
        self._double: tuple[Scalar, Scalar, Scalar, Scalar] | None = None

    def double_angle(self) -> tuple[Scalar, Scalar, Scalar, Scalar]:
        """s², s c, 2 s c, c² − s² of an axis-aligned joint, s signed by the axis direction."""
        if self._double is None:
            s = self.s if float(self.axis[self.k or 0]) > 0 else -self.s
            ss, sc = s * s, s * self.c
            self._double = (ss, sc, sc + sc, 1.0 - (ss + ss))
        return self._double

    def apply(self, v: Vec, inverse: bool = False) -> Vec:
        s = -self.s if inverse else self.s
        if self.k is not None:  # an axis-aligned joint: a plane rotation, sign by the axis direction
            k = self.k
            s = s if float(self.axis[k]) > 0 else -s
            i, j = (k + 1) % 3, (k + 2) % 3
            out: list[Scalar] = [0.0, 0.0, 0.0]
            out[k] = v[k]
            out[i] = total(mul(self.c, v[i]), -mul(s, v[j]))
            out[j] = total(mul(s, v[i]), mul(self.c, v[j]))
            return (out[0], out[1], out[2])
        # Rodrigues: R v = c v + s (a × v) + (1 − c)(a · v) a
        a = self.axis
        av = dot(a, v)
        return add(add(scale(self.c, v), scale(s, cross(a, v))), scale(mul(1.0 - self.c, av), a))

    def apply_symmetric(self, a: list[list[Scalar]]) -> list[list[Scalar]]:
        """For an axis-aligned joint the plane rotation by q uses the double angle: with
        δ = a_ii − a_jj in its plane (i, j), a'_ii = a_ii − (δ s² + 2 s c a_ij), a'_jj = a_jj + (same),
        a'_ij = δ s c + (c² − s²) a_ij, five operations per joint for s², s c, 2 s c, c² − s² shared
        by every matrix it moves, and fifteen per matrix instead of the twenty-seven of rotating
        its columns and then its rows. An unaligned joint rotates the columns, then the rows."""
        b = a
        if self.k is None:
            cols = [self.apply((b[0][c], b[1][c], b[2][c])) for c in range(3)]
            return [list(self.apply((cols[0][r], cols[1][r], cols[2][r]))) for r in range(3)]
        k = self.k
        ii, jj = (k + 1) % 3, (k + 2) % 3
        ss, sc, s2, c2 = self.double_angle()
        d = total(b[ii][ii], -b[jj][jj])
        x = total(mul(d, ss), mul(b[ii][jj], s2))
        out = [[0.0] * 3 for _ in range(3)]  # type: list[list[Scalar]]
        out[k][k] = b[k][k]
        out[ii][ii] = total(b[ii][ii], -x)
        out[jj][jj] = total(b[jj][jj], x)
        out[ii][jj] = out[jj][ii] = total(mul(d, sc), mul(b[ii][jj], c2))
        col = self.apply((b[0][k], b[1][k], b[2][k]))  # the plane rotation of column k
        for r in (ii, jj):
            out[r][k] = out[k][r] = col[r]
        return out


class JointType(ABC):
    """How one kind of joint moves its child frame about or along its unit axis a (its own frame)."""

    kind: ClassVar[str]  # the IR's joint kind
    label: ClassVar[str]  # as the design report names it
    urdf_type: ClassVar[str]  # the URDF <joint type="..."> it is read from
    # Pinocchio's joint models of this type (`JointModel.shortname()`), each with the index k of
    # the axis e_k it moves about or along, or None when it reads the axis from the model
    pinocchio_models: ClassVar[Mapping[str, int | None]]
    coordinate: ClassVar[str]  # what its coordinate q is: "angle" or "position"
    unit: ClassVar[str]  # of q: "rad" or "m"
    velocity_unit: ClassVar[str]  # of q̇
    bounded: ClassVar[bool]  # whether the URDF's position limits apply
    # Whether a constant turn about the axis after the placement commutes with the joint's motion
    # and can be added to its coordinate (design/spatial/fold.py)
    folds_turns_about_axis: ClassVar[bool]
    # Whether the joint's motion leaves unchanged the part of its link's inertia that is symmetric
    # about an aligned axis and has no moment about it, so that part may go to the parent link
    # (design/spatial/regroup.py)
    regroups_about_axis: ClassVar[bool]
    # Whether the joint only translates its link, so that the link's rotational inertia about its
    # origin (no mass, no first moment) moves as if fixed to the parent (design/spatial/regroup.py)
    regroups_rotation: ClassVar[bool]

    @abstractmethod
    def rotation(self, axis: Vec, q: Scalar) -> Rotation:
        """The rotation of the child frame at coordinate q (an angle folded by a turn included)."""

    @abstractmethod
    def offset(self, translation: Vec, rotation: Sequence[Sequence[float]], axis: Vec, q: Scalar) -> Vec:
        """The joint's origin in the parent's frame, for the placement (rotation E, translation t)."""

    @abstractmethod
    def subspace(self, axis: Vec) -> Motion:
        """S: the child's spatial motion per unit joint velocity, in the joint frame."""

    @abstractmethod
    def velocity(self, w: Vec, u: Vec, qd: Scalar, axis: Vec) -> Motion:
        """The child's (ω, υ) from its parent's (w, u) in the child frame: (w, u) + S q̇."""

    @abstractmethod
    def accelerations(
        self, w: Vec, al: Vec, ac: Vec, q: Scalar, qd: Scalar, qdd: Scalar, axis: Vec
    ) -> tuple[Vec, Vec, Vec]:
        """The child's ω, α and its origin's acceleration, from the parent's ω (w), α (al) and the
        acceleration of the child's origin as a point of the parent (ac), all in the child frame."""

    @abstractmethod
    def project(self, axis: Vec, f: Force) -> Scalar:
        """Sᵀ f: the joint torque [N m] or force [N] of a spatial force f = (n, f) in its frame."""

    @abstractmethod
    def composite_momentum(self, axis: Vec, mass: Scalar, first: Vec, rot: list[list[Scalar]]) -> Force:
        """I S: the momentum (about the origin, linear) of a composite inertia (mass, first moment,
        rotational part about the origin) moving with S at unit velocity."""

    def pinocchio_q(self, q: float) -> list[float]:
        """Pinocchio's configuration entries for the coordinate q."""
        return [q]


class Revolute(JointType):
    """A rotation by the angle q about the axis."""

    kind = "revolute"
    label = "revolute"
    urdf_type = "revolute"
    pinocchio_models: ClassVar[Mapping[str, int | None]] = {
        "JointModelRX": 0,
        "JointModelRY": 1,
        "JointModelRZ": 2,
        "JointModelRevoluteUnaligned": None,
    }
    coordinate = "angle"
    unit = "rad"
    velocity_unit = "rad/s"
    bounded = True
    folds_turns_about_axis = True
    regroups_about_axis = True
    regroups_rotation = False

    def rotation(self, axis: Vec, q: Scalar) -> Rotation:
        return AxisRotation(axis, ca.sin(q), ca.cos(q))

    def offset(self, translation: Vec, rotation: Sequence[Sequence[float]], axis: Vec, q: Scalar) -> Vec:
        return translation

    def subspace(self, axis: Vec) -> Motion:
        return (axis, ZERO)

    def velocity(self, w: Vec, u: Vec, qd: Scalar, axis: Vec) -> Motion:
        return add(w, scale(qd, axis)), u

    def accelerations(
        self, w: Vec, al: Vec, ac: Vec, q: Scalar, qd: Scalar, qdd: Scalar, axis: Vec
    ) -> tuple[Vec, Vec, Vec]:
        # ω_i = ω + q̇ a, α_i = α + q̈ a + ω × q̇ a; the origin does not move with the joint
        omega = add(w, scale(qd, axis))
        alpha = add(add(al, scale(qdd, axis)), cross(w, scale(qd, axis)))
        return omega, alpha, ac

    def project(self, axis: Vec, f: Force) -> Scalar:
        return dot(axis, f[0])

    def composite_momentum(self, axis: Vec, mass: Scalar, first: Vec, rot: list[list[Scalar]]) -> Force:
        return matvec(rot, axis), cross(axis, first)


class RevoluteUnbounded(Revolute):
    """A revolute joint without position limits (URDF `continuous`): hinfgen keeps its angle, where
    Pinocchio stores (cos q, sin q)."""

    label = "revolute (continuous)"
    urdf_type = "continuous"
    pinocchio_models: ClassVar[Mapping[str, int | None]] = {
        "JointModelRUBX": 0,
        "JointModelRUBY": 1,
        "JointModelRUBZ": 2,
        "JointModelRevoluteUnboundedUnaligned": None,
    }
    bounded = False

    def pinocchio_q(self, q: float) -> list[float]:
        return [math.cos(q), math.sin(q)]


class Prismatic(JointType):
    """A translation by q along the axis."""

    kind = "prismatic"
    label = "prismatic"
    urdf_type = "prismatic"
    pinocchio_models: ClassVar[Mapping[str, int | None]] = {
        "JointModelPX": 0,
        "JointModelPY": 1,
        "JointModelPZ": 2,
        "JointModelPrismaticUnaligned": None,
    }
    coordinate = "position"
    unit = "m"
    velocity_unit = "m/s"
    bounded = True
    folds_turns_about_axis = False
    regroups_about_axis = False
    regroups_rotation = True

    def rotation(self, axis: Vec, q: Scalar) -> Rotation:
        return FIXED

    def offset(self, translation: Vec, rotation: Sequence[Sequence[float]], axis: Vec, q: Scalar) -> Vec:
        return add(translation, matvec(rotation, scale(q, axis)))

    def subspace(self, axis: Vec) -> Motion:
        return (ZERO, axis)

    def velocity(self, w: Vec, u: Vec, qd: Scalar, axis: Vec) -> Motion:
        return w, add(u, scale(qd, axis))

    def accelerations(
        self, w: Vec, al: Vec, ac: Vec, q: Scalar, qd: Scalar, qdd: Scalar, axis: Vec
    ) -> tuple[Vec, Vec, Vec]:
        # the origin moves by d = q a in the child frame: a_i = a + q̈ a + α × d + ω × (ω × d) + 2 ω × ḋ
        d = scale(q, axis)
        dd = scale(qd, axis)
        acc = add(
            add(ac, scale(qdd, axis)),
            add(add(cross(al, d), cross(w, cross(w, d))), scale(2.0, cross(w, dd))),
        )
        return w, al, acc

    def project(self, axis: Vec, f: Force) -> Scalar:
        return dot(axis, f[1])

    def composite_momentum(self, axis: Vec, mass: Scalar, first: Vec, rot: list[list[Scalar]]) -> Force:
        return cross(first, axis), scale(mass, axis)


FIXED = Fixed()
REVOLUTE, REVOLUTE_UNBOUNDED, PRISMATIC = Revolute(), RevoluteUnbounded(), Prismatic()

# Every joint type hinfgen expresses, in the order messages and units list them.
JOINT_TYPES: tuple[JointType, ...] = (REVOLUTE, REVOLUTE_UNBOUNDED, PRISMATIC)


def by_pinocchio_model(shortname: str) -> tuple[JointType, int | None] | None:
    """The joint type of a Pinocchio joint model and the index of its axis (None: unaligned), or
    None when hinfgen cannot express that joint."""
    for t in JOINT_TYPES:
        if shortname in t.pinocchio_models:
            return t, t.pinocchio_models[shortname]
    return None


def coordinates(types: Iterable[JointType]) -> tuple[str, str, str]:
    """The unit of q, the unit of q̇ and the doc of q for a chain of these joint types: one unit
    ("rad") or each the chain uses ("rad or m"), in the order of `JOINT_TYPES`."""
    present = set(types)
    used = [t for t in JOINT_TYPES if t in present]
    units = list(dict.fromkeys(t.unit for t in used))
    velocities = list(dict.fromkeys(t.velocity_unit for t in used))
    names = list(dict.fromkeys(t.coordinate for t in used))
    doc = f"joint {names[0]}s" if len(names) == 1 else "joint coordinates"
    return " or ".join(units), " or ".join(velocities), doc
