"""The model the recursive algorithms read: a serial chain of joints and its links' parameters.

Pinocchio's conventions: joint i's frame sits at the constant placement (E_i, t_i) in its
parent's frame and then moves by its joint about or along its axis a_i (design/spatial/joints.py).
design/urdf.py reads a chain from a URDF; `planar.py` builds one for a planar arm.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from .algebra import Scalar, Vec, mul, total
from .joints import JointType


@dataclass(frozen=True)
class Joint:
    """One moving joint of the chain: the joint frame sits at `rotation`, `translation` in the
    parent joint's frame (the URDF origin), and the joint moves along or about `axis` of its own
    frame, as its `type` says."""

    name: str
    link: str  # the child link it moves
    type: JointType
    axis: tuple[float, float, float]  # unit
    rotation: tuple[tuple[float, float, float], ...]  # 3 x 3, snapped
    translation: tuple[float, float, float]  # [m]
    mass: float  # [kg] of the body it moves (fixed children merged)
    com: tuple[float, float, float]  # [m] centre of mass in the joint frame
    inertia: tuple[float, float, float, float, float, float]  # [kg m^2] about the com: xx, yy, zz, xy, xz, yz
    lower: float | None  # position limits [type.unit]; None when the URDF gives none or an empty range
    upper: float | None
    velocity: float | None  # [type.velocity_unit]
    effort: float | None  # [N m or N]
    damping: float  # viscous friction [N m s/rad]
    friction: float  # Coulomb friction [N m]

    @property
    def kind(self) -> str:
        """The IR's joint kind."""
        return self.type.kind

    @property
    def continuous(self) -> bool:
        """A URDF `continuous` joint: no position limits."""
        return not self.type.bounded


@dataclass(frozen=True)
class Chain:
    source: str  # the URDF path as the arm file names it, for messages
    base_link: str
    tip_link: str
    joints: tuple[Joint, ...]
    locked: tuple[tuple[str, float], ...]  # locked joints and their values
    snapped: int  # rotation entries snapped to 0 or ±1
    sha256: str  # of the URDF file's bytes
    off_chain: tuple[str, ...] = ()  # the locked joints `lock_off_chain` locked (at 0)


Inertia6 = tuple[float, float, float, float, float, float]


def inertia_entries(t: Sequence[Sequence[float]]) -> Inertia6:
    """The six entries xx, yy, zz, xy, xz, yz of a symmetric 3 × 3 inertia tensor, as `Joint`
    and `LinkParams` store it."""
    return (float(t[0][0]), float(t[1][1]), float(t[2][2]), float(t[0][1]), float(t[0][2]), float(t[1][2]))


@dataclass
class LinkParams:
    """One link's inertial parameters in its joint's frame; numbers or SX symbols."""

    mass: Scalar  # [kg]
    com: Vec  # [m] centre of mass
    inertia: tuple[Scalar, Scalar, Scalar, Scalar, Scalar, Scalar]  # [kg m^2] about the com: xx, yy, zz, xy, xz, yz

    def inertia_about_origin(self) -> list[list[Scalar]]:
        """The link's rotational inertia about its joint frame's origin: I_c − m [c]×[c]× [kg m²]."""
        xx, yy, zz, xy, xz, yz = self.inertia
        cx, cy, cz = self.com
        m = self.mass

        def par(a: Scalar, b: Scalar) -> Scalar:
            return mul(m, mul(a, b))

        return [
            [total(xx, par(cy, cy), par(cz, cz)), total(xy, -par(cx, cy)), total(xz, -par(cx, cz))],
            [total(xy, -par(cx, cy)), total(yy, par(cx, cx), par(cz, cz)), total(yz, -par(cy, cz))],
            [total(xz, -par(cx, cz)), total(yz, -par(cy, cz)), total(zz, par(cx, cx), par(cy, cy))],
        ]


def nominal(chain: Chain) -> list[LinkParams]:
    """The URDF's link parameters."""
    return [LinkParams(j.mass, j.com, j.inertia) for j in chain.joints]
