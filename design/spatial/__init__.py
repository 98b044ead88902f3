"""Rigid-body dynamics of a spatial serial chain by recursive algorithms, in CasADi SX.

One algorithm per file, each documenting its inputs, shapes and units where it is declared:

    rnea.py       τ = ID(q, q̇, q̈) by recursive Newton–Euler (and C q̇, G from it)
    rnea_derivatives.py  ∂τ/∂q, ∂τ/∂q̇ by the recursive derivative algorithm (Carpentier and Mansard)
    crba.py       M(q) by the composite rigid-body algorithm
    aba.py        q̈ = FD(q, q̇, τ) by the articulated-body algorithm
    coriolis.py   C(q, q̇) by body-level factorisation
    energy.py     kinetic and potential energy, for checks
    regroup.py    link inertias with the part their joint leaves unchanged moved to the parent
    fold.py       constant turns about a joint's axis folded into its coordinate
    mdh.py        the chain re-framed in modified Denavit–Hartenberg frames
    kinematics.py frames, and vectors, forces and inertias carried between them
    body.py       the Newton–Euler equations of one link
    joints.py     one class per joint type, asked by every algorithm above
    chain.py      the chain and its link parameters; planar.py builds one for a planar arm
    algebra.py    3-vector and spatial algebra that skips constant zeros and ±1

Everything is expressed in body (joint) frames, in Pinocchio's conventions. Link parameters may
be numbers (folded into the graph) or SX symbols (the `*_param` functions): per link its mass m,
centre of mass c (3, in the joint frame) and inertia about the centre of mass (6: xx, yy, zz,
xy, xz, yz). Each formula's derivation is written beside it; docs/spatial-notes.md gives the
overview.
"""

from .aba import aba
from .algebra import Vec
from .chain import Chain, Joint, LinkParams, nominal
from .coriolis import coriolis_matrix
from .crba import crba
from .energy import energies
from .fold import turn_tip
from .mdh import MdhRow, reframe
from .planar import planar_chain, planar_gravity
from .rnea import rnea
from .rnea_derivatives import Frame, rnea_derivatives

__all__ = [
    "Chain",
    "Frame",
    "Joint",
    "LinkParams",
    "MdhRow",
    "aba",
    "coriolis_matrix",
    "crba",
    "energies",
    "nominal",
    "planar_chain",
    "planar_gravity",
    "reframe",
    "rnea",
    "rnea_derivatives",
    "turn_tip",
    "Vec",
]
