"""The named casadi.Functions generated for one arm.

Each function names its inputs and outputs; the names become the Rust argument names, and the
units and docs given here become the Rust doc comments.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import casadi as ca
import numpy as np

from . import control, hinf
from .config import ArmConfig
from .model import Dynamics, Params, derive, ldlt_solve
from .sampling import Sampling, analyse


@dataclass(frozen=True)
class Port:
    name: str
    rows: int
    cols: int
    unit: str
    doc: str


@dataclass
class FunctionSpec:
    function: ca.Function
    doc: str
    inputs: tuple[Port, ...]
    outputs: tuple[Port, ...]


# The functions that the benchmarks time against CasADi's C and the op table lists.
BENCHMARKED = (
    "mass_matrix",
    "coriolis_vector",
    "gravity",
    "inverse_dynamics",
    "forward_dynamics",
    "computed_torque",
    "hinf_torque",
)

# The runtime physical parameters of every `*_param` function: (name, unit, doc), one value per
# link. Codegen groups them into the `Params` struct of the generated `Arm` trait.
PARAM_PORTS = (
    ("mass", "kg", "link masses"),
    ("length", "m", "link lengths"),
    ("com", "m", "centre-of-mass distances from each link's joint, along the link"),
    ("inertia", "kg m^2", "link inertias about their centres of mass"),
)


@dataclass
class Design:
    """Everything design/ computes for one arm before export."""

    config: ArmConfig
    a: np.ndarray  # error-system matrix (2n, 2n)
    q: np.ndarray  # Lyapunov weight used (2n, 2n): the file's Q, scaled in mode "optimal_q_scale"
    p: np.ndarray  # Lyapunov matrix (2n, 2n)
    certificate: hinf.Certificate
    sampling: Sampling  # what running the designed loop needs: rates, control period, RK4 step
    functions: list[FunctionSpec]


Binding = tuple[ca.SX, Port]  # a symbol or expression and the port it becomes


def _function(name: str, doc: str, inputs: list[Binding], outputs: list[Binding]) -> FunctionSpec:
    """A casadi.Function over (symbol, Port) pairs, with common subexpressions eliminated."""
    exprs = ca.cse([ca.densify(e) for e, _ in outputs])
    f = ca.Function(
        name,
        [s for s, _ in inputs],
        exprs,
        [port.name for _, port in inputs],
        [port.name for _, port in outputs],
    )
    return FunctionSpec(f, doc, tuple(p for _, p in inputs), tuple(p for _, p in outputs))


def _dynamics_functions(
    cfg: ArmConfig, params: Params, extra: list[Binding], suffix: str, note: str
) -> tuple[list[FunctionSpec], Dynamics]:
    n = cfg.n
    q, qd = ca.SX.sym("q", n), ca.SX.sym("qd", n)
    qdd, tau = ca.SX.sym("qdd", n), ca.SX.sym("tau", n)
    dyn = derive(q, qd, params, cfg.angles, cfg.gravity.reference)
    m, c, g = dyn.mass_matrix, dyn.coriolis_matrix, dyn.gravity
    cqd = dyn.coriolis_vector
    P_q = (q, Port("q", n, 1, "rad", "joint angles"))
    P_qd = (qd, Port("qd", n, 1, "rad/s", "joint velocities"))
    v = []
    v.append(
        _function(
            "mass_matrix" + suffix,
            "Mass matrix M(q) = ∂²T/∂q̇²." + note,
            [P_q, *extra],
            [(m, Port("m", n, n, "kg m^2", "M(q), symmetric positive definite"))],
        )
    )
    v.append(
        _function(
            "coriolis_matrix" + suffix,
            "Coriolis matrix C(q, q̇) from the Christoffel symbols of M, so that Ṁ − 2C is skew-symmetric." + note,
            [P_q, P_qd, *extra],
            [(c, Port("c", n, n, "kg m^2/s", "C(q, q̇)"))],
        )
    )
    v.append(
        _function(
            "coriolis_vector" + suffix,
            "Coriolis and centripetal torques C(q, q̇) q̇." + note,
            [P_q, P_qd, *extra],
            [(cqd, Port("cqd", n, 1, "N m", "C(q, q̇) q̇"))],
        )
    )
    v.append(
        _function(
            "gravity" + suffix,
            "Gravity torques G(q) = ∂V/∂q." + note,
            [P_q, *extra],
            [(g, Port("g", n, 1, "N m", "G(q)"))],
        )
    )
    v.append(
        _function(
            "inverse_dynamics" + suffix,
            "Inverse dynamics τ = M(q) q̈ + C(q, q̇) q̇ + G(q)." + note,
            [P_q, P_qd, (qdd, Port("qdd", n, 1, "rad/s^2", "joint accelerations")), *extra],
            [(ca.mtimes(m, qdd) + cqd + g, Port("tau", n, 1, "N m", "joint torques"))],
        )
    )
    v.append(
        _function(
            "forward_dynamics" + suffix,
            "Forward dynamics q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − G(q)), by an LDLᵀ solve unrolled into the code." + note,
            [P_q, P_qd, (tau, Port("tau", n, 1, "N m", "joint torques")), *extra],
            [(ldlt_solve(m, tau - cqd - g), Port("qdd", n, 1, "rad/s^2", "joint accelerations"))],
        )
    )
    v.append(
        _function(
            "kinetic_energy" + suffix,
            "Kinetic energy T(q, q̇)." + note,
            [P_q, P_qd, *extra],
            [(dyn.energies.kinetic, Port("t", 1, 1, "J", "kinetic energy"))],
        )
    )
    v.append(
        _function(
            "potential_energy" + suffix,
            "Potential energy V(q) of gravity." + note,
            [P_q, *extra],
            [(dyn.energies.potential, Port("v", 1, 1, "J", "potential energy"))],
        )
    )
    return v, dyn


def check_control_period(
    cfg: ArmConfig, cert: hinf.Certificate, designed: Sampling, at: Callable[[float], Sampling]
) -> None:
    """Refuse a design whose sampled loop is unstable at `[hinf] control_period`; for a target γ,
    state the best γ* achievable at that period (the loop slows down as r grows, so the smallest
    r whose longest stable period reaches it gives the best γ*)."""
    period = cfg.hinf.control_period
    if period is None or designed.max_period >= period:
        return
    src, limit = cfg.source, designed.max_period
    if cfg.hinf.mode != "target_gamma":
        raise hinf.DesignError(
            f"{src}: hinf.control_period: the designed loop (r = {cert.r:.6g}) is stable only for control periods "
            f"<= {limit:.6g} s, not {period:.6g} s; increase controller.r, lower the gains or sample faster"
        )
    lo, hi = cert.r, cert.r
    while at(hi).max_period < period:
        lo, hi = hi, hi * 10.0
        if hi > 1e12 * cert.r:
            raise hinf.DesignError(
                f"{src}: hinf.control_period: {period:.6g} s is too long even for computed torque alone with these "
                "gains; lower controller.kp and controller.kv or sample faster"
            )
    for _ in range(40):  # bisection in log r
        mid = float(np.sqrt(lo * hi))
        lo, hi = (lo, mid) if at(mid).max_period >= period else (mid, hi)
    best = hinf.gamma_star(hi, cert.beta_star)
    raise hinf.DesignError(
        f"{src}: hinf.target_gamma, hinf.control_period: γ = {cfg.hinf.target_gamma:.6g} needs r = {cert.r:.6g}, "
        f"whose sampled loop is stable only for control periods <= {limit:.6g} s, not {period:.6g} s. The best "
        f"achievable at {period:.6g} s is γ* = {best:.6g} (r = {hi:.6g})"
    )


def build(cfg: ArmConfig) -> Design:
    """Derive the arm's dynamics and controllers as named casadi.Functions."""
    n = cfg.n
    ctl = cfg.controller
    a = control.error_system(ctl.kp, ctl.kv)

    nominal = Params(
        mass=[link.mass for link in cfg.links],
        length=[link.length for link in cfg.links],
        com=[link.com for link in cfg.links],
        inertia=[link.inertia for link in cfg.links],
        gravity=cfg.gravity.magnitude,
    )
    specs, dyn = _dynamics_functions(cfg, nominal, [], "", "")

    # The H∞ design: β*, γ*, and the r (or Q scale) of the chosen mode.
    cert, q_used, p = hinf.design(
        cfg.source,
        cfg.hinf,
        mass_matrix=next(s.function for s in specs if s.function.name() == "mass_matrix"),
        n=n,
        kp=ctl.kp,
        kv=ctl.kv,
        q0=ctl.q,
        w=ctl.w,
        r_file=ctl.r,
        r_given=ctl.r_given,
    )

    # Controllers, on the nominal model.
    q, qd = dyn.q, dyn.qd
    q_ref, qd_ref, qdd_ref = ca.SX.sym("q_ref", n), ca.SX.sym("qd_ref", n), ca.SX.sym("qdd_ref", n)
    e, ed = ca.SX.sym("e", n), ca.SX.sym("ed", n)
    m, g = dyn.mass_matrix, dyn.gravity
    cqd = dyn.coriolis_vector
    refs = [
        (q, Port("q", n, 1, "rad", "measured joint angles")),
        (qd, Port("qd", n, 1, "rad/s", "measured joint velocities")),
        (q_ref, Port("q_ref", n, 1, "rad", "reference joint angles")),
        (qd_ref, Port("qd_ref", n, 1, "rad/s", "reference joint velocities")),
        (qdd_ref, Port("qdd_ref", n, 1, "rad/s^2", "reference joint accelerations")),
    ]
    err, errd = q_ref - q, qd_ref - qd
    tau_ctc = control.computed_torque(m, cqd, g, err, errd, qdd_ref, ctl.kp, ctl.kv)
    specs.append(
        _function(
            "computed_torque",
            "Computed-torque tracking law, eq. (7): τ = M(q)(q̈_ref + K_v ė + K_p e) + C(q, q̇) q̇ + G(q), e = q_ref − q.",
            refs,
            [(tau_ctc, Port("tau", n, 1, "N m", "joint torques"))],
        )
    )
    specs.append(
        _function(
            "hinf_auxiliary",
            "Global H∞ auxiliary input, eq. (8): u = (1/r) M(q)⁻¹ (P₂₁ e + P₂₂ ė), with the designed r.",
            [
                (q, Port("q", n, 1, "rad", "measured joint angles")),
                (e, Port("e", n, 1, "rad", "tracking error q_ref − q")),
                (ed, Port("ed", n, 1, "rad/s", "velocity error qd_ref − qd")),
            ],
            [(control.hinf_auxiliary(m, e, ed, p, cert.r), Port("u", n, 1, "N m", "auxiliary torque"))],
        )
    )
    u = control.hinf_auxiliary(m, err, errd, p, cert.r)
    specs.append(
        _function(
            "hinf_torque",
            "Global H∞ tracking law, eq. (9): τ = computed_torque(...) + u, u from eq. (8).",
            refs,
            [(tau_ctc + u, Port("tau", n, 1, "N m", "joint torques"))],
        )
    )

    # The parametric twin of every dynamics function, for plants that differ from the model.
    psyms = [(ca.SX.sym(name, n), Port(name, n, 1, unit, doc)) for name, unit, doc in PARAM_PORTS]
    by_name = {name: [s[i] for i in range(n)] for (s, _), (name, _, _) in zip(psyms, PARAM_PORTS, strict=True)}
    symbolic = Params(
        mass=by_name["mass"],
        length=by_name["length"],
        com=by_name["com"],
        inertia=by_name["inertia"],
        gravity=cfg.gravity.magnitude,
    )
    param_specs, _ = _dynamics_functions(
        cfg, symbolic, psyms, "_param", " The physical parameters are runtime arguments."
    )
    specs.extend(param_specs)
    named = {s.function.name(): s.function for s in specs}

    def at(r: float) -> Sampling:
        return analyse(named["mass_matrix"], named["gravity"], ctl.kp, ctl.kv, p, r, [cert.maximiser])

    sampling = at(cert.r)
    if cfg.hinf.control_period is not None:
        check_control_period(cfg, cert, sampling, at)
    return Design(config=cfg, a=a, q=q_used, p=p, certificate=cert, sampling=sampling, functions=specs)
