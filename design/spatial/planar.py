"""A planar arm as a spatial chain, so that the recursive algorithms can derive it too."""

from __future__ import annotations

from collections.abc import Sequence

from .algebra import Scalar, Vec
from .chain import Chain, Joint, LinkParams
from .joints import REVOLUTE_UNBOUNDED


def planar_chain(
    mass: Sequence[Scalar], length: Sequence[Scalar], com: Sequence[Scalar], inertia: Sequence[Scalar]
) -> tuple[Chain, list[LinkParams]]:
    """A planar arm (relative angles) as a spatial chain of z-axis revolute joints: joint i sits at
    the end of link i − 1 along its x axis, link i's centre of mass at (c_i, 0, 0), and the link
    at q = 0 points along the base's x axis. `planar_gravity` gives the gravity vector that
    makes angle 0 point in the arm's reference direction."""
    n = len(mass)
    joints = []
    for i in range(n):
        joints.append(
            Joint(
                name=f"joint{i + 1}",
                link=f"link{i + 1}",
                type=REVOLUTE_UNBOUNDED,
                axis=(0.0, 0.0, 1.0),
                rotation=((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)),
                translation=(length[i - 1] if i > 0 else 0.0, 0.0, 0.0),  # type: ignore[arg-type]
                mass=0.0,
                com=(0.0, 0.0, 0.0),
                inertia=(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
                lower=None,
                upper=None,
                velocity=None,
                effort=None,
                damping=0.0,
                friction=0.0,
            )
        )
    chain = Chain(
        source="<planar>", base_link="base", tip_link=f"link{n}", joints=tuple(joints), locked=(), snapped=0, sha256=""
    )
    links = [LinkParams(mass[i], (com[i], 0.0, 0.0), (0.0, 0.0, inertia[i], 0.0, 0.0, 0.0)) for i in range(n)]
    return chain, links


def planar_gravity(magnitude: float, reference: str) -> Vec:
    """The base-frame gravity vector of a planar arm whose angle 0 points `reference` (x is angle 0)."""
    g = {"up": (-magnitude, 0.0, 0.0), "down": (magnitude, 0.0, 0.0), "horizontal": (0.0, -magnitude, 0.0)}
    if reference not in g:
        raise ValueError(f"unknown reference direction {reference!r}")
    return g[reference]
