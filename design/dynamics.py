"""One arm's dynamics as CasADi SX, by each derivation its model has.

A URDF arm is derived by the recursive spatial algorithms (design/spatial/); a planar arm from
its energies (design/model.py) and, to measure against them, by the same recursive algorithms
on its spatial chain. design/functions.py turns these expressions into the generated functions,
and `derivations` hands them to the control laws (design/control.py).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from . import control, spatial
from .config import ArmConfig
from .model import Energies, Params, derive, ldlt_solve
from .ssa import ops_after_cse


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
    # ID's derivatives by the recursive derivative algorithm, where the model has a spatial chain:
    # label -> (∂ID/∂q, ∂ID/∂q̇ (free of q̈), the frames it ran in), beside the AD of every ID graph.
    id_derivatives: dict[str, tuple[ca.SX, ca.SX, str]] = field(default_factory=dict)
    # A URDF arm's numeric model: the frames its recursions ran in (`framing`).
    framing: Framing | None = None


@dataclass(frozen=True)
class Framing:
    """The frames a URDF arm's numeric recursions run in: "urdf" (the URDF's joint frames, the
    last one turned by `turn_tip`) or "mdh" (design/spatial/mdh.py), whichever makes inverse
    dynamics and M cheaper after CSE; the arm's MDH table, and both framings' op counts."""

    chosen: str
    table: tuple[spatial.MdhRow, ...]
    gravity: tuple[float, float, float]  # [m/s²] in the MDH base frame
    ops: dict[str, int]  # framing -> ops of inverse dynamics + M after CSE


Scalar = float | ca.SX


def _nonzero(a: Scalar) -> bool:
    return not (isinstance(a, (int, float)) and a == 0.0)


def with_armature(m: ca.SX, armature: Sequence[Scalar]) -> ca.SX:
    """M(q) + diag(armature): each joint's reflected rotor inertia on M's diagonal (a zero
    number adds nothing to the graph)."""
    out = ca.SX(m)
    for i, a in enumerate(armature):
        if _nonzero(a):
            out[i, i] = out[i, i] + a
    return out


def armature_torque(armature: Sequence[Scalar], qdd: ca.SX) -> ca.SX:
    """diag(armature) q̈: the torque the rotors' inertia takes."""
    return ca.vertcat(*[a * qdd[i] if _nonzero(a) else ca.SX(0.0) for i, a in enumerate(armature)])


def armature_energy(armature: Sequence[Scalar], qd: ca.SX) -> ca.SX:
    """½ Σ armature_i q̇_i²: the rotors' kinetic energy."""
    terms = [0.5 * a * qd[i] ** 2 for i, a in enumerate(armature) if _nonzero(a)]
    return sum(terms, ca.SX(0.0))


def framing(
    chain: spatial.Chain, params: Sequence[spatial.LinkParams], gravity: spatial.Vec, force: str | None = None
) -> tuple[spatial.Chain, list[spatial.LinkParams], spatial.Vec, Framing | None]:
    """The chain, links and gravity the recursions run on. Numeric links: the URDF's frames
    (with `turn_tip`) or the modified Denavit–Hartenberg frames of `spatial.reframe`, whichever
    gives inverse dynamics and M(q) fewer operations after CSE (the URDF's on a tie), so that no
    arm gets slower; the joint-space functions are the same in either. Symbolic links (the
    `_param` twins, whose arguments are the URDF's parameters) keep the URDF's frames. `force`
    ("urdf" or "mdh") takes that framing of numeric links instead, to measure it."""
    turned, turned_params = spatial.turn_tip(chain, params)
    if not all(isinstance(x, float) for p in params for x in (p.mass, *p.com, *p.inertia)):
        return turned, turned_params, gravity, None
    re, re_params, re_g, table = spatial.reframe(chain, params, gravity)
    n = len(chain.joints)
    q, qd, qdd = ca.SX.sym("q", n), ca.SX.sym("qd", n), ca.SX.sym("qdd", n)
    ops = {
        label: ops_after_cse([q, qd, qdd], [spatial.rnea(c, p, q, qd, qdd, g), spatial.crba(c, p, q)])
        for label, (c, p, g) in {"urdf": (turned, turned_params, gravity), "mdh": (re, re_params, re_g)}.items()
    }
    chosen = force or ("mdh" if ops["mdh"] < ops["urdf"] else "urdf")
    record = Framing(chosen, table, (float(re_g[0]), float(re_g[1]), float(re_g[2])), ops)
    if chosen == "mdh":
        return re, re_params, re_g, record
    return turned, turned_params, gravity, record


def urdf_arm(
    cfg: ArmConfig,
    params: list[spatial.LinkParams],
    armature: Sequence[Scalar],
    q: ca.SX,
    qd: ca.SX,
    qdd: ca.SX,
    tau: ca.SX,
    force: str | None = None,
) -> Dynamics:
    """A URDF arm's dynamics by the recursive spatial algorithms; C and forward dynamics each by
    several, to measure. q, q̇, q̈ (n × 1) [each joint's unit], τ (n × 1) [N m or N]; `armature`
    (n) [kg m² or kg] joins M's diagonal (and so inverse and forward dynamics and T), as
    Pinocchio's `model.armature` does; `force` as `framing`'s."""
    assert cfg.chain is not None
    # numeric links only: the `_param` twins keep the URDF's joint frames for their arguments
    nominal = params
    chain, params, g, frames = framing(cfg.chain, params, cfg.gravity_vector, force)
    h = spatial.rnea(chain, params, q, qd, None, (0.0, 0.0, 0.0))
    m_rigid = spatial.crba(chain, params, q)
    m = with_armature(m_rigid, armature)
    c_rnea = 0.5 * ca.jacobian(h, qd)
    c_body = spatial.coriolis_matrix(chain, params, q, qd)
    j = ca.jacobian(ca.mtimes(m_rigid, qd), q)
    fd_crba = ldlt_solve(m, tau - spatial.rnea(chain, params, q, qd, None, g))
    # the potential energy depends on the base frame's origin: the URDF's frames
    energies = spatial.energies(*spatial.turn_tip(cfg.chain, nominal), q, qd, cfg.gravity_vector)
    return Dynamics(
        q=q,
        qd=qd,
        mass_matrix=m,
        coriolis_matrix=c_body,
        coriolis_vector=h,
        gravity=spatial.rnea(chain, params, q, None, None, g),
        qdd=qdd,
        inverse_dynamics=spatial.rnea(chain, params, q, qd, qdd, g) + armature_torque(armature, qdd),
        forward_dynamics=fd_crba,
        energies=Energies(energies.kinetic + armature_energy(armature, qd), energies.potential),
        # the armature's diag(a) q̈ depends on neither q nor q̇: the rigid chain's derivatives are ID's
        id_derivatives=carpentier_mansard(chain, params, q, qd, qdd, g),
        framing=frames,
        alternatives={
            "coriolis_matrix": {
                "rnea_jacobian": (c_rnea, " As ½ ∂(C q̇)/∂q̇ of the recursive Newton–Euler C q̇."),
                "body_factorisation": (
                    c_body,
                    " By the body-level factorisation of Echeandia and Wensing (2021): composite inertias, "
                    "inertia rates and momenta, and three forces per joint carried to the earlier joints.",
                ),
                "christoffel_m": (
                    0.5 * (ca.jtimes(m_rigid, q, qd) + j - j.T),
                    " As ½ (Ṁ + J − Jᵀ), J = ∂(M q̇)/∂q, of the CRBA M (the Christoffel sum, closed form).",
                ),
            },
            "forward_dynamics": {
                "crba_ldlt": (
                    fd_crba,
                    " With M by the composite rigid-body algorithm and C q̇ + G by recursive Newton–Euler.",
                ),
                "aba": (
                    spatial.aba(chain, params, q, qd, tau, g, armature),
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
# The frames the recursive derivative algorithm runs in (design/spatial/rnea_derivatives.py), each
# a candidate: label -> (frame, how the IR's docs say it).
CM_FRAMES: dict[str, tuple[spatial.Frame, str]] = {
    "recursive_cm": ("joint", "each joint's quantities in its own frame"),
    "recursive_cm_base": ("base", "every quantity in the base frame"),
}


def carpentier_mansard(
    chain: spatial.Chain,
    params: Sequence[spatial.LinkParams],
    q: ca.SX,
    qd: ca.SX,
    qdd: ca.SX,
    gravity: spatial.Vec,
    t: ca.DM | None = None,
) -> dict[str, tuple[ca.SX, ca.SX, str]]:
    """∂ID/∂q and ∂ID/∂q̇ of the chain by the recursive derivative algorithm, in each frame of
    `CM_FRAMES`. With `t`, the chain's coordinates are T x for the arm's x, and the derivatives
    in x are Tᵀ (∂ID/∂q) T (the torques in x are Tᵀ τ)."""
    out = {}
    for label, (frame, where) in CM_FRAMES.items():
        if t is None:
            dq, dqd = spatial.rnea_derivatives(chain, params, q, qd, qdd, gravity, frame)
        else:
            tm = ca.DM(t)
            x = [ca.mtimes(tm, v) for v in (q, qd, qdd)]
            dq, dqd = spatial.rnea_derivatives(chain, params, x[0], x[1], x[2], gravity, frame)
            dq, dqd = ca.mtimes(tm.T, ca.mtimes(dq, tm)), ca.mtimes(tm.T, ca.mtimes(dqd, tm))
        out[label] = (dq, dqd, where)
    return out


def planar_arm(
    cfg: ArmConfig, params: Params, armature: Sequence[Scalar], q: ca.SX, qd: ca.SX, qdd: ca.SX, tau: ca.SX
) -> Dynamics:
    """The Lagrangian derivation, and the recursive one of the same arm as candidates to measure.
    `armature` (n) [kg m²] joins M's diagonal in the arm's own coordinates q (for absolute
    angles: rotors that turn with each link's absolute angle, as base-mounted drives do)."""
    dyn = derive(q, qd, params, cfg.angles, cfg.gravity.reference)
    m, cqd, g = with_armature(dyn.mass_matrix, armature), dyn.coriolis_vector, dyn.gravity
    rec = _planar_recursive(cfg, params, armature, q, qd, qdd, tau)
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
        energies=Energies(dyn.energies.kinetic + armature_energy(armature, qd), dyn.energies.potential),
        how={},
        alternatives=alternatives,
        id_derivatives=_planar_derivatives(cfg, params, q, qd, qdd),
    )


def _planar_recursive(
    cfg: ArmConfig, params: Params, armature: Sequence[Scalar], q: ca.SX, qd: ca.SX, qdd: ca.SX, tau: ca.SX
) -> dict[str, ca.SX]:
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
    m = with_armature(ca.mtimes(tt, ca.mtimes(spatial.crba(chain, links, qr), tm)), armature)
    h = ca.mtimes(tt, spatial.rnea(chain, links, qr, qdr, None, (0.0, 0.0, 0.0)))
    bias = ca.mtimes(tt, spatial.rnea(chain, links, qr, qdr, None, grav))
    return {
        "mass_matrix": m,
        "coriolis_matrix": 0.5 * ca.jacobian(h, qd),
        "coriolis_vector": h,
        "gravity": ca.mtimes(tt, spatial.rnea(chain, links, qr, None, None, grav)),
        "inverse_dynamics": ca.mtimes(tt, spatial.rnea(chain, links, qr, qdr, qddr, grav))
        + armature_torque(armature, qdd),
        "forward_dynamics": ldlt_solve(m, tau - bias),
    }


def _planar_derivatives(
    cfg: ArmConfig, params: Params, q: ca.SX, qd: ca.SX, qdd: ca.SX
) -> dict[str, tuple[ca.SX, ca.SX, str]]:
    """ID's derivatives by the recursive derivative algorithm on the planar arm's spatial chain
    (relative angles q_rel = T θ, as `_planar_recursive`); the armature's torque depends on
    neither q nor q̇."""
    chain, links = spatial.planar_chain(params.mass, params.length, params.com, params.inertia)
    grav = spatial.planar_gravity(params.gravity, cfg.gravity.reference)
    t = np.eye(cfg.n)
    if cfg.angles == "absolute":
        t = t - np.eye(cfg.n, k=-1)
    found = carpentier_mansard(chain, links, q, qd, qdd, grav, ca.DM(t))
    return {label: (dq, dqd, "the chain of z-axis joints, " + where) for label, (dq, dqd, where) in found.items()}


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
