"""One arm's dynamics as CasADi SX, by each derivation its model has.

A URDF arm is derived by the recursive spatial algorithms (design/spatial/); a planar arm from
its energies (design/model.py) and, to measure against them, by the same recursive algorithms
on its spatial chain. design/functions.py turns these expressions into the generated functions,
and `derivations` hands them to the control laws (design/control.py).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from . import control, spatial
from .config import ArmConfig
from .model import Energies, Params, derive, ldlt_solve


@dataclass
class Dynamics:
    """One arm's dynamics as SX over (q, q̇) and the symbols q̈ and τ, however derived."""

    q: ca.SX
    qd: ca.SX
    mass_matrix: ca.SX
    coriolis_matrix: ca.SX
    coriolis_vector: ca.SX
    gravity: ca.SX
    qdd: ca.SX
    inverse_dynamics: ca.SX  # of the symbol `qdd`
    forward_dynamics: ca.SX  # of the symbol `tau`
    energies: Energies
    how: dict[str, str]  # function name -> the sentence saying how it is derived
    # Functions with several derivations to measure: name -> label -> (expression, how).
    alternatives: dict[str, dict[str, tuple[ca.SX, str]]] = field(default_factory=dict)


def urdf_arm(cfg: ArmConfig, params: list[spatial.LinkParams], q: ca.SX, qd: ca.SX, qdd: ca.SX, tau: ca.SX) -> Dynamics:
    """A URDF arm's dynamics by the recursive spatial algorithms; C and forward dynamics each by
    several, to measure. q, q̇, q̈ (n × 1) [each joint's unit], τ (n × 1) [N m or N]."""
    assert cfg.chain is not None
    # numeric links only: the `_param` twins keep the URDF's joint frames for their arguments
    chain, params = spatial.turn_tip(cfg.chain, params)
    g = cfg.gravity_vector
    h = spatial.rnea(chain, params, q, qd, None, (0.0, 0.0, 0.0))
    m = spatial.crba(chain, params, q)
    c_rnea = 0.5 * ca.jacobian(h, qd)
    c_body = spatial.coriolis_matrix(chain, params, q, qd)
    j = ca.jacobian(ca.mtimes(m, qd), q)
    fd_crba = ldlt_solve(m, tau - spatial.rnea(chain, params, q, qd, None, g))
    return Dynamics(
        q=q,
        qd=qd,
        mass_matrix=m,
        coriolis_matrix=c_body,
        coriolis_vector=h,
        gravity=spatial.rnea(chain, params, q, None, None, g),
        qdd=qdd,
        inverse_dynamics=spatial.rnea(chain, params, q, qd, qdd, g),
        forward_dynamics=fd_crba,
        energies=spatial.energies(chain, params, q, qd, g),
        alternatives={
            "coriolis_matrix": {
                "rnea_jacobian": (c_rnea, " As ½ ∂(C q̇)/∂q̇ of the recursive Newton–Euler C q̇."),
                "body_factorisation": (
                    c_body,
                    " By the body-level factorisation of Echeandia and Wensing (2021): composite inertias, "
                    "inertia rates and momenta, and three forces per joint carried to the earlier joints.",
                ),
                "christoffel_m": (
                    0.5 * (ca.jtimes(m, q, qd) + j - j.T),
                    " As ½ (Ṁ + J − Jᵀ), J = ∂(M q̇)/∂q, of the CRBA M (the Christoffel sum, closed form).",
                ),
            },
            "forward_dynamics": {
                "crba_ldlt": (
                    fd_crba,
                    " With M by the composite rigid-body algorithm and C q̇ + G by recursive Newton–Euler.",
                ),
                "aba": (
                    spatial.aba(chain, params, q, qd, tau, g),
                    " By the articulated-body algorithm (no M is formed; the LDLᵀ solve is not used).",
                ),
            },
        },
        how={
            "mass_matrix": " By the composite rigid-body algorithm.",
            "coriolis_vector": " By recursive Newton–Euler at q̈ = 0, g = 0.",
            "gravity": " By recursive Newton–Euler at q̇ = q̈ = 0.",
            "inverse_dynamics": " By recursive Newton–Euler.",
            "kinetic_energy": " From the body velocities.",
            "potential_energy": " From the world positions of the centres of mass.",
        },
    )


LAGRANGIAN = " From the energies (Lagrangian derivation)."
# The sentences reach the IR's docs and so the generated functions' doc comments.
RECURSIVE = " By the recursive spatial algorithms of a chain of z-axis joints (see design/spatial/)."


def planar_arm(cfg: ArmConfig, params: Params, q: ca.SX, qd: ca.SX, qdd: ca.SX, tau: ca.SX) -> Dynamics:
    """The Lagrangian derivation, and the recursive one of the same arm as candidates to measure."""
    dyn = derive(q, qd, params, cfg.angles, cfg.gravity.reference)
    m, cqd, g = dyn.mass_matrix, dyn.coriolis_vector, dyn.gravity
    rec = _planar_recursive(cfg, params, q, qd, qdd, tau)
    lagrangian = {
        "mass_matrix": m,
        "coriolis_matrix": dyn.coriolis_matrix,
        "coriolis_vector": cqd,
        "gravity": g,
        "inverse_dynamics": ca.mtimes(m, qdd) + cqd + g,
        "forward_dynamics": ldlt_solve(m, tau - cqd - g),
    }
    alternatives = {
        name: {"lagrangian": (e, LAGRANGIAN), "recursive": (rec[name], RECURSIVE)} for name, e in lagrangian.items()
    }
    return Dynamics(
        q=q,
        qd=qd,
        mass_matrix=m,
        coriolis_matrix=dyn.coriolis_matrix,
        coriolis_vector=cqd,
        gravity=g,
        qdd=qdd,
        inverse_dynamics=lagrangian["inverse_dynamics"],
        forward_dynamics=lagrangian["forward_dynamics"],
        energies=dyn.energies,
        how={},
        alternatives=alternatives,
    )


def _planar_recursive(cfg: ArmConfig, params: Params, q: ca.SX, qd: ca.SX, qdd: ca.SX, tau: ca.SX) -> dict[str, ca.SX]:
    """The planar arm's dynamics by RNEA and CRBA on its spatial chain. The chain's coordinates
    are relative angles; absolute angles θ map to them linearly, q_rel = T θ, so the functions
    of θ are Tᵀ f(T θ, T θ̇, …) for torques and T⁻¹ q̈_rel for accelerations."""
    n = cfg.n
    chain, links = spatial.planar_chain(params.mass, params.length, params.com, params.inertia)
    grav = spatial.planar_gravity(params.gravity, cfg.gravity.reference)
    t = np.eye(n)
    if cfg.angles == "absolute":
        t = t - np.eye(n, k=-1)
    tm = ca.DM(t)
    qr, qdr, qddr = ca.mtimes(tm, q), ca.mtimes(tm, qd), ca.mtimes(tm, qdd)
    tt = tm.T
    m = ca.mtimes(tt, ca.mtimes(spatial.crba(chain, links, qr), tm))
    h = ca.mtimes(tt, spatial.rnea(chain, links, qr, qdr, None, (0.0, 0.0, 0.0)))
    bias = ca.mtimes(tt, spatial.rnea(chain, links, qr, qdr, None, grav))
    return {
        "mass_matrix": m,
        "coriolis_matrix": 0.5 * ca.jacobian(h, qd),
        "coriolis_vector": h,
        "gravity": ca.mtimes(tt, spatial.rnea(chain, links, qr, None, None, grav)),
        "inverse_dynamics": ca.mtimes(tt, spatial.rnea(chain, links, qr, qdr, qddr, grav)),
        "forward_dynamics": ldlt_solve(m, tau - bias),
    }


def derivations(cfg: ArmConfig, dyn: Dynamics) -> list[control.Derivation]:
    """The derivations of the model the laws are written on: for a URDF arm one recursive
    Newton–Euler pass (at the law's commanded acceleration); for a planar arm the Lagrangian
    M, C q̇, G and the recursive algorithms, to measure against each other."""
    if cfg.chain is not None:
        return [
            control.Derivation(
                "recursive",
                "",
                dyn.mass_matrix,
                dyn.coriolis_vector,
                dyn.gravity,
                lambda qdd: ca.substitute(dyn.inverse_dynamics, dyn.qdd, qdd),
            )
        ]
    m, cqd, g = dyn.mass_matrix, dyn.coriolis_vector, dyn.gravity
    rec = {name: alt["recursive"][0] for name, alt in dyn.alternatives.items()}
    return [
        control.Derivation("lagrangian", LAGRANGIAN, m, cqd, g, lambda qdd: ca.mtimes(m, qdd) + cqd + g),
        control.Derivation(
            "recursive",
            RECURSIVE,
            rec["mass_matrix"],
            rec["coriolis_vector"],
            rec["gravity"],
            lambda qdd: ca.substitute(rec["inverse_dynamics"], dyn.qdd, qdd),
        ),
    ]
