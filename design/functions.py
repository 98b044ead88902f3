"""The named casadi.Functions generated for one arm.

Each function names its inputs and outputs; the names become the Rust argument names, and the
units and docs given here become the Rust doc comments.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from . import control, dynamics, hinf, spatial
from .config import ArmConfig, ConfigError
from .model import Params, ldlt_solve
from .sampling import MAX_CONDITION, Sampling, analyse, conditioning
from .spatial import joints
from .ssa import op_count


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
    # When several derivations were built and the cheapest shipped: derivation -> op count.
    alternatives: dict[str, int] = field(default_factory=dict)


# The functions that the benchmarks time against CasADi's C and the op table lists.
BENCHMARKED = (
    "mass_matrix",
    "coriolis_vector",
    "gravity",
    "inverse_dynamics",
    "forward_dynamics",
    *(law.name for law in control.LAWS if law.benchmarked),
)

# The runtime physical parameters of every `*_param` function, per arm model: (name, values per
# link, unit, doc). Codegen groups them into the model's `Params` struct of the generated crate.
PARAM_PORTS = {
    "planar": (
        ("mass", 1, "kg", "link masses"),
        ("length", 1, "m", "link lengths"),
        ("com", 1, "m", "centre-of-mass distances from each link's joint, along the link"),
        ("inertia", 1, "kg m^2", "link inertias about their centres of mass"),
        ("armature", 1, "kg m^2", "reflected rotor inertias of the joints, added to M's diagonal"),
    ),
    "spatial": (
        ("mass", 1, "kg", "link masses"),
        ("com", 3, "m", "centres of mass in each joint's frame (x, y, z)"),
        (
            "inertia",
            6,
            "kg m^2",
            "link inertias about their centres of mass, in the joint frame (xx, yy, zz, xy, xz, yz)",
        ),
        (
            "armature",
            1,
            "kg m^2",
            "reflected rotor inertias of the joints (kg for a prismatic joint), added to M's diagonal",
        ),
    ),
}


def nominal_parameters(cfg: ArmConfig) -> dict[str, np.ndarray]:
    """The nominal value of every runtime parameter: an (n, size) array each."""
    if cfg.chain is not None:
        joints = cfg.chain.joints
        return {
            "mass": np.array([[j.mass] for j in joints]),
            "com": np.array([j.com for j in joints]),
            "inertia": np.array([j.inertia for j in joints]),
            "armature": np.array([[a] for a in cfg.armature]),
        }
    return {name: np.array([[getattr(lk, name)] for lk in cfg.links]) for name, _, _, _ in PARAM_PORTS["planar"]}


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
    framing: dynamics.Framing | None = None  # a URDF arm's: the frames its numeric recursions ran in


Binding = tuple[ca.SX, Port]  # a symbol or expression and the port it becomes


def _cheapest(
    name: str,
    doc: str,
    inputs: list[Binding],
    port: Port | list[Port],
    candidates: Mapping[str, tuple[ca.SX | list[ca.SX], str]],
) -> FunctionSpec:
    """Each candidate derivation (label -> expression, or one expression per port of a tuple
    function, and how it is derived) after CSE; the one with the fewest operations is shipped,
    and every candidate's count is recorded."""
    ports = port if isinstance(port, list) else [port]

    def outputs(e: ca.SX | list[ca.SX]) -> list[Binding]:
        return list(zip(e if isinstance(e, list) else [e], ports, strict=True))

    built = {label: (_function(name, doc + how, inputs, outputs(e)), how) for label, (e, how) in candidates.items()}
    counts = {label: op_count(spec.function) for label, (spec, _) in built.items()}
    best = min(counts, key=lambda label: (counts[label], label))
    spec = built[best][0]
    others = ", ".join(f"{label} {c}" for label, c in sorted(counts.items()))
    spec.doc += f" The cheapest of the derivations measured after CSE (ops: {others})."
    spec.alternatives = counts
    return spec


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
    cfg: ArmConfig,
    params: Params | list[spatial.LinkParams],
    armature: list[dynamics.Scalar],
    extra: list[Binding],
    suffix: str,
    note: str,
) -> tuple[list[FunctionSpec], dynamics.Dynamics]:
    n = cfg.n
    q, qd = ca.SX.sym("q", n), ca.SX.sym("qd", n)
    qdd, tau = ca.SX.sym("qdd", n), ca.SX.sym("tau", n)
    if isinstance(params, Params):
        dyn = dynamics.planar_arm(cfg, params, armature, q, qd, qdd, tau)
    else:
        dyn = dynamics.urdf_arm(cfg, params, armature, q, qd, qdd, tau)
    m, c, g = dyn.mass_matrix, dyn.coriolis_matrix, dyn.gravity
    cqd = dyn.coriolis_vector
    types: list[joints.JointType] = [joints.REVOLUTE] if cfg.chain is None else [j.type for j in cfg.chain.joints]
    unit, velocity_unit, coordinates = joints.coordinates(types)
    P_q = (q, Port("q", n, 1, unit, coordinates))
    P_qd = (qd, Port("qd", n, 1, velocity_unit, "joint velocities"))

    def doc(name: str, text: str) -> str:
        return text + dyn.how.get(name, "") + note

    P_qdd = (qdd, Port("qdd", n, 1, "rad/s^2", "joint accelerations"))
    P_tau = (tau, Port("tau", n, 1, "N m", "joint torques"))
    fd_doc = "Forward dynamics q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − G(q))" + (
        "." if cfg.chain is not None else ", by an LDLᵀ solve unrolled into the code."
    )
    table: list[tuple[str, str, list[Binding], ca.SX, Port]] = [
        (
            "mass_matrix",
            "Mass matrix M(q) = ∂²T/∂q̇².",
            [P_q, *extra],
            m,
            Port("m", n, n, "kg m^2", "M(q), symmetric positive definite"),
        ),
        (
            "coriolis_matrix",
            "Coriolis matrix C(q, q̇) from the Christoffel symbols of M, so that Ṁ − 2C is skew-symmetric.",
            [P_q, P_qd, *extra],
            c,
            Port("c", n, n, "kg m^2/s", "C(q, q̇)"),
        ),
        (
            "coriolis_vector",
            "Coriolis and centripetal torques C(q, q̇) q̇.",
            [P_q, P_qd, *extra],
            cqd,
            Port("cqd", n, 1, "N m", "C(q, q̇) q̇"),
        ),
        ("gravity", "Gravity torques G(q) = ∂V/∂q.", [P_q, *extra], g, Port("g", n, 1, "N m", "G(q)")),
        (
            "inverse_dynamics",
            "Inverse dynamics τ = M(q) q̈ + C(q, q̇) q̇ + G(q).",
            [P_q, P_qd, P_qdd, *extra],
            dyn.inverse_dynamics,
            Port("tau", n, 1, "N m", "joint torques"),
        ),
        (
            "forward_dynamics",
            fd_doc,
            [P_q, P_qd, P_tau, *extra],
            dyn.forward_dynamics,
            Port("qdd", n, 1, "rad/s^2", "joint accelerations"),
        ),
        (
            "kinetic_energy",
            "Kinetic energy T(q, q̇).",
            [P_q, P_qd, *extra],
            dyn.energies.kinetic,
            Port("t", 1, 1, "J", "kinetic energy"),
        ),
        (
            "potential_energy",
            "Potential energy V(q) of gravity.",
            [P_q, *extra],
            dyn.energies.potential,
            Port("v", 1, 1, "J", "potential energy"),
        ),
    ]
    v = []
    for name, text, inputs, expr, port in table:
        if name in dyn.alternatives:
            options = {label: (e, how + note) for label, (e, how) in dyn.alternatives[name].items()}
            v.append(_cheapest(name + suffix, text, inputs, port, options))
        else:
            v.append(_function(name + suffix, doc(name, text), inputs, [(expr, port)]))
    if not suffix:
        v.extend(_derivative_functions(n, dyn, P_q, P_qd, P_qdd, P_tau))
    return v, dyn


def symmetric_from_lower(x: ca.SX) -> ca.SX:
    """The symmetric matrix whose lower triangle is x's: for M⁻¹ from an LDLᵀ solve of I, the
    entries above the diagonal are then never computed (their back substitutions drop out)."""
    n = x.shape[0]
    out = ca.SX.zeros(n, n)
    for i in range(n):
        for j in range(n):
            out[i, j] = x[max(i, j), min(i, j)]
    return out


def ldlt_solve_columns(m: ca.SX, b: ca.SX) -> ca.SX:
    """X = M⁻¹ B column by column by the unrolled LDLᵀ (design/model.py); the factorisation is
    built once per column and CSE keeps one copy of it."""
    return ca.horzcat(*[ldlt_solve(m, b[:, j]) for j in range(b.shape[1])])


def _derivative_functions(
    n: int, dyn: dynamics.Dynamics, P_q: Binding, P_qd: Binding, P_qdd: Binding, P_tau: Binding
) -> list[FunctionSpec]:
    """The nominal model's first derivatives: ∂ID/∂q, ∂ID/∂q̇, ∂FD/∂q, ∂FD/∂q̇ and M⁻¹ = ∂FD/∂τ.

    Each from several derivations, the cheapest after CSE shipped: CasADi's AD (`ca.jacobian`)
    of every recursive or Lagrangian ID and FD graph the model has; ∂ID/∂q̇ also as 2 C(q, q̇)
    (C q̇ is a quadratic form in q̇ with symmetric Christoffel symbols, so ∂(C q̇)/∂q̇ = 2C; M q̈
    and G do not depend on q̇); ∂FD/∂x as −M⁻¹ ∂ID/∂x at q̈ = FD (differentiate M q̈ + h = τ at
    fixed τ: M ∂q̈/∂x + ∂ID/∂x = 0), M⁻¹ by the unrolled LDLᵀ, ∂ID/∂x by AD or, where the model
    has a spatial chain, by the recursive derivative algorithm of Carpentier and Mansard
    (`dyn.id_derivatives`, design/spatial/rnea_derivatives.py); and M⁻¹ as the LDLᵀ solve of I
    or AD of FD in τ (FD is affine in τ)."""
    q, qd, qdd, tau = P_q[0], P_qd[0], P_qdd[0], P_tau[0]
    ids = dyn.alternatives.get("inverse_dynamics", {"rnea": (dyn.inverse_dynamics, "")})
    fds = dyn.alternatives.get("forward_dynamics", {"fd": (dyn.forward_dynamics, "")})
    cs = dyn.alternatives.get("coriolis_matrix", {"c": (dyn.coriolis_matrix, "")})
    zero = ca.SX.zeros(n, 1)
    m = dyn.mass_matrix
    fd = dyn.forward_dynamics  # q̈ at which −M⁻¹ ∂ID/∂x is evaluated

    def ad(expr: ca.SX, x: ca.SX) -> ca.SX:
        return ca.jacobian(expr, x)

    did_dq = {
        f"ad_{k}": (ad(e, q), f" By CasADi's AD (ca.jacobian) of the {k.replace('_', ' ')} inverse dynamics.{h}")
        for k, (e, h) in ids.items()
    }
    did_dqd = {
        f"ad_{k}": (
            ad(ca.substitute(e, qdd, zero), qd),
            f" By CasADi's AD (ca.jacobian) of the {k.replace('_', ' ')} inverse dynamics.{h}",
        )
        for k, (e, h) in ids.items()
    }
    did_dqd |= {
        f"two_c_{k}": (2.0 * e, f" As 2 C(q, q̇) (∂(C q̇)/∂q̇ = 2C for the Christoffel C).{h}") for k, (e, h) in cs.items()
    }
    cm = " By the recursive derivative algorithm of Carpentier and Mansard (2018)"
    for k, (e_q, e_qd, where) in dyn.id_derivatives.items():
        how = (
            f"{cm}, {where}: the motions and their partials outwards, the composite inertias, rates and forces "
            "back (as Pinocchio's computeRNEADerivatives)."
        )
        did_dq[k] = (e_q, how)
        did_dqd[k] = (ca.substitute(e_qd, qdd, zero), how)
    solved = ldlt_solve_columns(m, ca.SX.eye(n))
    minv = {
        "ldlt": (solved, " As the unrolled LDLᵀ solve of M X = I."),
        "ldlt_lower": (
            symmetric_from_lower(solved),
            " As the lower triangle of the unrolled LDLᵀ solve of M X = I, mirrored (M⁻¹ is symmetric).",
        ),
    }
    minv |= {
        f"ad_{k}": (ad(e, tau), f" By CasADi's AD of the forward dynamics in τ (it is affine in τ).{h}")
        for k, (e, h) in fds.items()
    }
    dfd: dict[str, dict[str, tuple[ca.SX, str]]] = {"q": {}, "qd": {}}
    for x, key, did in ((q, "q", did_dq), (qd, "qd", did_dqd)):
        for k, (e, h) in fds.items():
            dfd[key][f"ad_{k}"] = (
                ad(e, x),
                f" By CasADi's AD (ca.jacobian) of the {k.replace('_', ' ')} forward dynamics.{h}",
            )
        for k, (e, _how) in did.items():
            if not k.startswith("ad_"):
                continue
            at = ca.substitute(e, qdd, fd)
            dfd[key][f"minv_id_{k.removeprefix('ad_')}"] = (
                -ldlt_solve_columns(m, at),
                f" As −M⁻¹ ∂ID/∂x at q̈ = FD(q, q̇, τ), ∂ID/∂x by AD of the {k.removeprefix('ad_').replace('_', ' ')} "
                "inverse dynamics, M⁻¹ by the unrolled LDLᵀ.",
            )
        for k, (_q, _qd, where) in dyn.id_derivatives.items():
            at = ca.substitute(did[k][0], qdd, fd)
            dfd[key][f"minv_id_{k}"] = (
                -ldlt_solve_columns(m, at),
                f"{cm} for ∂ID/∂x ({where}), then −M⁻¹ ∂ID/∂x at q̈ = FD(q, q̇, τ) (as computeABADerivatives does), "
                "M⁻¹ by the unrolled LDLᵀ.",
            )
    separate = [
        _cheapest(
            "inverse_dynamics_dq",
            "∂τ/∂q of the inverse dynamics τ = ID(q, q̇, q̈) (n × n, row i the torque of joint i).",
            [P_q, P_qd, P_qdd],
            Port("did_dq", n, n, "N m/rad", "∂ID/∂q"),
            did_dq,
        ),
        _cheapest(
            "inverse_dynamics_dqd",
            "∂τ/∂q̇ of the inverse dynamics (n × n); it does not depend on q̈, and ∂ID/∂q̈ is M(q) (`mass_matrix`).",
            [P_q, P_qd],
            Port("did_dqd", n, n, "N m s/rad", "∂ID/∂q̇"),
            did_dqd,
        ),
        _cheapest(
            "forward_dynamics_dq",
            "∂q̈/∂q of the forward dynamics q̈ = FD(q, q̇, τ) (n × n).",
            [P_q, P_qd, P_tau],
            Port("dfd_dq", n, n, "1/s^2", "∂FD/∂q"),
            dfd["q"],
        ),
        _cheapest(
            "forward_dynamics_dqd",
            "∂q̈/∂q̇ of the forward dynamics q̈ = FD(q, q̇, τ) (n × n).",
            [P_q, P_qd, P_tau],
            Port("dfd_dqd", n, n, "1/s", "∂FD/∂q̇"),
            dfd["qd"],
        ),
        _cheapest(
            "mass_matrix_inverse",
            "M(q)⁻¹, which is also ∂FD/∂τ (n × n, symmetric positive definite).",
            [P_q],
            Port("minv", n, n, "1/(kg m^2)", "M(q)⁻¹"),
            minv,
        ),
    ]
    best = {spec.function.name(): min(spec.alternatives, key=lambda k: (spec.alternatives[k], k)) for spec in separate}
    return [*separate, *_fused_derivatives(n, dyn, P_q, P_qd, P_qdd, P_tau, did_dq, did_dqd, dfd, minv, best)]


def _fused_derivatives(
    n: int,
    dyn: dynamics.Dynamics,
    P_q: Binding,
    P_qd: Binding,
    P_qdd: Binding,
    P_tau: Binding,
    did_dq: dict[str, tuple[ca.SX, str]],
    did_dqd: dict[str, tuple[ca.SX, str]],
    dfd: dict[str, dict[str, tuple[ca.SX, str]]],
    minv: dict[str, tuple[ca.SX, str]],
    best: dict[str, str],
) -> list[FunctionSpec]:
    """What one call of Pinocchio's computeRNEADerivatives or computeABADerivatives gives, as one
    function each, whose three matrices share their kinematics, M and its LDLᵀ after CSE:
    `inverse_dynamics_derivatives` (∂ID/∂q, ∂ID/∂q̇, M) and `forward_dynamics_derivatives`
    (∂FD/∂q, ∂FD/∂q̇, M⁻¹). The candidates pair the separate functions' derivations of one family
    (the same algorithm for every matrix), and their separately cheapest ones (`best`: function
    name -> label)."""
    q, qd, qdd, tau = P_q[0], P_qd[0], P_qdd[0], P_tau[0]
    m, fd = dyn.mass_matrix, dyn.forward_dynamics
    ids: dict[str, tuple[list[ca.SX], str]] = {}
    pairs = {(k, k) for k in did_dq if k in did_dqd}
    pairs.add((best["inverse_dynamics_dq"], best["inverse_dynamics_dqd"]))
    for k_q, k_qd in sorted(pairs):
        label = k_q if k_q == k_qd else f"{k_q}+{k_qd}"
        how = f" ∂ID/∂q:{did_dq[k_q][1]} ∂ID/∂q̇:{did_dqd[k_qd][1]} M as `mass_matrix`."
        ids[label] = ([did_dq[k_q][0], did_dqd[k_qd][0], m], how)
    fds: dict[str, tuple[list[ca.SX], str]] = {}
    # −M⁻¹ [∂ID/∂q, ∂ID/∂q̇, −I] at q̈ = FD through one LDLᵀ of M, for each ∂ID derivation
    for k in sorted(k for k in did_dq if k in did_dqd and f"minv_id_{k.removeprefix('ad_')}" in dfd["q"]):
        at = ca.substitute(ca.horzcat(did_dq[k][0], did_dqd[k][0]), qdd, fd)
        x = ldlt_solve_columns(m, ca.horzcat(-at, ca.SX.eye(n)))
        label = f"minv_id_{k.removeprefix('ad_')}"
        fds[label] = ([x[:, 0:n], x[:, n : 2 * n], symmetric_from_lower(x[:, 2 * n : 3 * n])], dfd["q"][label][1])
    for k, (e, h) in dyn.alternatives.get("forward_dynamics", {"fd": (fd, "")}).items():
        fds[f"ad_{k}"] = (
            [ca.jacobian(e, q), ca.jacobian(e, qd), ca.jacobian(e, tau)],
            f" By CasADi's AD (ca.jacobian) of the {k.replace('_', ' ')} forward dynamics in q, q̇ and τ.{h}",
        )
    b_q, b_qd, b_m = best["forward_dynamics_dq"], best["forward_dynamics_dqd"], best["mass_matrix_inverse"]
    fds[f"{b_q}+{b_qd}+{b_m}"] = (
        [dfd["q"][b_q][0], dfd["qd"][b_qd][0], minv[b_m][0]],
        f" ∂FD/∂q:{dfd['q'][b_q][1]} ∂FD/∂q̇:{dfd['qd'][b_qd][1]} M⁻¹:{minv[b_m][1]}",
    )
    return [
        _cheapest(
            "inverse_dynamics_derivatives",
            "∂τ/∂q, ∂τ/∂q̇ and ∂τ/∂q̈ = M(q) of the inverse dynamics τ = ID(q, q̇, q̈) in one call, as Pinocchio's "
            "computeRNEADerivatives gives them (each n × n, row i the torque of joint i).",
            [P_q, P_qd, P_qdd],
            [
                Port("did_dq", n, n, "N m/rad", "∂ID/∂q"),
                Port("did_dqd", n, n, "N m s/rad", "∂ID/∂q̇"),
                Port("m", n, n, "kg m^2", "M(q) = ∂ID/∂q̈"),
            ],
            ids,
        ),
        _cheapest(
            "forward_dynamics_derivatives",
            "∂q̈/∂q, ∂q̈/∂q̇ and ∂q̈/∂τ = M(q)⁻¹ of the forward dynamics q̈ = FD(q, q̇, τ) in one call, as Pinocchio's "
            "computeABADerivatives gives them (each n × n).",
            [P_q, P_qd, P_tau],
            [
                Port("dfd_dq", n, n, "1/s^2", "∂FD/∂q"),
                Port("dfd_dqd", n, n, "1/s", "∂FD/∂q̇"),
                Port("minv", n, n, "1/(kg m^2)", "M(q)⁻¹ = ∂FD/∂τ"),
            ],
            fds,
        ),
    ]


# The suggested r keeps the sampled loop stable at this multiple of the control period.
PERIOD_MARGIN = 1.25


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
        # The smallest r whose loop is stable at the period with a margin, rounded up to two digits.
        needed = hinf.smallest_stable_r(lambda r: at(r).max_period, PERIOD_MARGIN * period, cert.r, halvings=8)
        if needed is None:
            fix = "even computed torque alone is unstable at it: lower controller.kp and controller.kv or sample faster"
        else:
            digits = 10.0 ** (np.floor(np.log10(needed)) - 1.0)
            fix = (
                f"controller.r = {float(np.ceil(needed / digits) * digits):.2g} or more is stable at "
                f"{PERIOD_MARGIN:g} × that period; or lower the gains, or sample faster"
            )
        raise hinf.DesignError(
            f"{src}: controller.r, hinf.control_period: the designed loop (r = {cert.r:.6g}) is stable only for "
            f"control periods <= {limit:.6g} s, not {period:.6g} s; {fix}"
        )
    hi = hinf.smallest_stable_r(lambda r: at(r).max_period, period, cert.r)
    if hi is None:
        raise hinf.DesignError(
            f"{src}: hinf.control_period: {period:.6g} s is too long even for computed torque alone with these "
            "gains; lower controller.kp and controller.kv or sample faster"
        )
    best = hinf.gamma_star(hi, cert.beta_star)
    raise hinf.DesignError(
        f"{src}: hinf.target_gamma, hinf.control_period: γ = {cfg.hinf.target_gamma:.6g} needs r = {cert.r:.6g}, "
        f"whose sampled loop is stable only for control periods <= {limit:.6g} s, not {period:.6g} s. The best "
        f"achievable at {period:.6g} s is γ* = {best:.6g} (r = {hi:.6g})"
    )


# The laws a closed-loop function is built for: those of the reference signals, as the simulator runs them.
CLOSED_LOOP_LAWS = ("computed_torque", "hinf_torque")
# The functions the arm crate's `lanes` module prints on two f64 lanes: the closed-loop functions
# (their Jacobians are for analysis, not for the simulator's inner loop).
LANES = tuple("closed_loop_" + law for law in CLOSED_LOOP_LAWS)
# The functions the arm crate's `single` module leaves out: it prints every other one in f32. They
# are those of several outputs, which its table `single::FUNCTIONS` cannot call by name and
# nothing runs in single precision (the firmware, a study's f32 law and `make f32-error` call the
# functions of one output); the closed-loop Jacobians are most of an arm's code.
DOUBLE_ONLY = (
    *LANES,
    *(f + "_jacobian" for f in LANES),
    "inverse_dynamics_derivatives",
    "forward_dynamics_derivatives",
)


def _framing_choice(mdh: FunctionSpec, urdf: FunctionSpec) -> FunctionSpec:
    """The cheaper after CSE of a closed-loop function whose law runs on the nominal model in MDH
    frames and the same whose law runs in the URDF's frames (design/dynamics.py `framing`)."""
    a, b = op_count(mdh.function), op_count(urdf.function)
    best = urdf if b < a else mdh
    where = "the URDF's frames" if b < a else "the MDH frames"
    best.doc += f" Its law runs on the nominal model in {where}, the cheaper here (ops: mdh {a}, urdf {b})."
    return best


def closed_loop_functions(
    n: int, shipped: dict[str, FunctionSpec], design_inputs: list[Binding], psyms: list[Binding]
) -> list[FunctionSpec]:
    """One function per law of `CLOSED_LOOP_LAWS` that closes the loop in one graph: the law on the
    nominal model, its torque saturated at ±effort, plus the torque from outside (friction,
    disturbances, stops), into the plant's forward dynamics with the runtime parameters.

    The simulator's rate of a continuous law is this function: built from the shipped functions
    (their calls inlined) and CSE'd as one graph, so the sines, cosines and kinematics the law and
    the plant share are computed once. The H∞ law's torque is computed torque plus the auxiliary
    input, as the simulator composes it from the separate functions."""
    named = {name: spec.function for name, spec in shipped.items()}
    # The law's signal ports (q, q̇, q_ref, q̇_ref, q̈_ref), then the torques from outside.
    law_ports = shipped["computed_torque"].inputs[:5]
    q, qd, q_ref, qd_ref, qdd_ref = (ca.SX.sym(p.name, n) for p in law_ports)
    tau_ext, effort = ca.SX.sym("tau_ext", n), ca.SX.sym("effort", n)
    gains = [sym for sym, _ in design_inputs]
    params = [sym for sym, _ in psyms]
    signals: list[Binding] = [
        *zip((q, qd, q_ref, qd_ref, qdd_ref), law_ports, strict=True),
        (
            tau_ext,
            Port("tau_ext", n, 1, "N m", "torque from outside the controller: stops minus friction and disturbances"),
        ),
        (effort, Port("effort", n, 1, "N m", "the actuators' torque limits (> 0; infinite: none)")),
    ]
    ctc = named["computed_torque"](q, qd, q_ref, qd_ref, qdd_ref, *gains)
    aux = named["hinf_auxiliary"](q, q_ref - q, qd_ref - qd, *gains)
    torques = {"computed_torque": (ctc, ca.SX.zeros(n, 1)), "hinf_torque": (ctc + aux, aux)}
    out = []
    for law in CLOSED_LOOP_LAWS:
        command, u = torques[law]
        tau = ca.fmin(ca.fmax(command, -effort), effort)
        qdd = named["forward_dynamics_param"](q, qd, tau + tau_ext, *params)
        doc = (
            f"The closed loop under {law}: the plant's q̈ = forward_dynamics_param(q, q̇, τ + τ_ext, p), with "
            f"τ = {law}(...) saturated at ±effort on the nominal model, in one graph."
        )
        inputs = [*signals, *design_inputs, *psyms]
        out.append(
            _function(
                "closed_loop_" + law,
                doc,
                inputs,
                [
                    (qdd, Port("qdd", n, 1, "rad/s^2", "the plant's joint accelerations")),
                    (tau, Port("tau", n, 1, "N m", "the applied torque: the law's, saturated at ±effort")),
                    (u, Port("u", n, 1, "N m", "the H∞ auxiliary input (zero under computed torque)")),
                ],
            )
        )
        out.append(closed_loop_jacobian(law, named, inputs, q, qd, tau, tau_ext, qdd, params))
    return out


# The closed-loop Jacobian's outputs: (name, unit, doc), each n × n.
JACOBIAN_PORTS = (
    ("dqdd_dq", "1/s^2", "∂q̈/∂q of the plant's acceleration under the loop"),
    ("dqdd_dqd", "1/s", "∂q̈/∂q̇ of the plant's acceleration under the loop"),
    ("dqdd_dtau", "1/(kg m^2)", "∂q̈/∂τ_ext: the plant's M_p(q)⁻¹"),
    ("dtau_dq", "N m/rad", "∂τ/∂q of the applied (saturated) torque; zero rows on saturated joints"),
    ("dtau_dqd", "N m s/rad", "∂τ/∂q̇ of the applied (saturated) torque; zero rows on saturated joints"),
)


def closed_loop_jacobian(
    law: str,
    named: dict[str, ca.Function],
    inputs: list[Binding],
    q: ca.SX,
    qd: ca.SX,
    tau: ca.SX,
    tau_ext: ca.SX,
    qdd: ca.SX,
    params: list[ca.SX],
) -> FunctionSpec:
    """The Jacobian of `closed_loop_<law>` in the state (q, q̇) and τ_ext, at a frozen reference:
    the plant's ∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ_ext and the law's ∂τ/∂q, ∂τ/∂q̇, for linear analysis.

    Two derivations, the cheaper shipped: CasADi's AD of the fused graph, and the chain rule
    through the plant, q̈ = FD_p(q, q̇, τ(q, q̇) + τ_ext) ⇒ ∂q̈/∂x = M_p⁻¹ (∂τ/∂x − ∂ID_p/∂x) at
    the q̈ the loop gives (M_p q̈ + h_p(q, q̇) = τ + τ_ext differentiated), with one LDLᵀ of
    M_p for the 2n columns and I. The saturation min(max(τ, −e), e) differentiates to zero on
    a saturated joint in both."""
    n = q.shape[0]
    ports = [Port(name, n, n, unit, doc) for name, unit, doc in JACOBIAN_PORTS]
    dtau_dq, dtau_dqd = ca.jacobian(tau, q), ca.jacobian(tau, qd)
    ad = [ca.jacobian(qdd, q), ca.jacobian(qdd, qd), ca.jacobian(qdd, tau_ext), dtau_dq, dtau_dqd]
    a = ca.SX.sym("a", n)  # the plant's acceleration, substituted by the loop's
    id_p = named["inverse_dynamics_param"](q, qd, a, *params)
    did_dq = ca.substitute(ca.jacobian(id_p, q), a, qdd)
    did_dqd = ca.substitute(ca.jacobian(ca.substitute(id_p, a, ca.SX.zeros(n, 1)), qd), a, qdd)
    m_p = named["mass_matrix_param"](q, *params)
    x = ldlt_solve_columns(m_p, ca.horzcat(dtau_dq - did_dq, dtau_dqd - did_dqd, ca.SX.eye(n)))
    chain = [x[:, 0:n], x[:, n : 2 * n], x[:, 2 * n : 3 * n], dtau_dq, dtau_dqd]
    doc = (
        f"The Jacobian of closed_loop_{law} at a frozen reference, its inputs exactly: ∂q̈/∂q, ∂q̈/∂q̇ of the "
        "plant's acceleration, ∂q̈/∂τ_ext = M_p⁻¹, and ∂τ/∂q, ∂τ/∂q̇ of the applied, saturated torque (each "
        "n × n, row i joint i)."
    )
    return _cheapest(
        f"closed_loop_{law}_jacobian",
        doc,
        inputs,
        ports,
        {
            "ad": (ad, " By CasADi's AD of the fused closed-loop graph."),
            "chain": (
                chain,
                " By the chain rule through the plant: M_p⁻¹ (∂τ/∂x − ∂ID_p/∂x) at the loop's q̈, ∂τ and ∂ID_p by AD, "
                "M_p⁻¹ by one unrolled LDLᵀ.",
            ),
        },
    )


def check_mass_matrix(cfg: ArmConfig, mass_matrix: ca.Function) -> None:
    """Refuse an arm whose M(q) is singular to working precision somewhere, naming the joint
    along which it is (M's eigenvector of the smallest eigenvalue) and the link values to change.
    Each value is within its range (bounds.py); it is their combination that fails."""
    found = conditioning(mass_matrix, cfg.n, cfg.limits)
    if found.condition <= MAX_CONDITION:
        return
    j = found.joint
    at = ", ".join(f"{x:.3g}" for x in found.at)
    shown = "infinite" if not np.isfinite(found.condition) else f"{found.condition:.3g}"
    why = (
        f"M(q) is singular to double precision along joint {j + 1} at q = [{at}] (condition number {shown}, "
        f"more than {MAX_CONDITION:.0e})"
    )
    if cfg.chain is not None:
        joint = cfg.chain.joints[j]
        raise ConfigError(
            f"{cfg.source}: urdf: {cfg.chain.source}: link {joint.link!r} (moved by joint {joint.name!r}): {why}; "
            "the inertia this joint moves is too small beside the rest of the arm's: give the link more mass or "
            "inertia about the joint axis"
        )
    raise ConfigError(
        f"{cfg.source}: links[{j}].mass, links[{j}].com, links[{j}].inertia: {why}; the inertia joint {j + 1} moves "
        f"is too small beside the rest of the arm's: raise links[{j}]'s mass, com or inertia, or bring the links' "
        "masses and lengths within a few orders of magnitude of each other"
    )


def _nominal(cfg: ArmConfig) -> Params | list[spatial.LinkParams]:
    """The arm's nominal parameters, as the dynamics take them."""
    if cfg.chain is not None:
        return spatial.nominal(cfg.chain)
    return Params(
        mass=[link.mass for link in cfg.links],
        length=[link.length for link in cfg.links],
        com=[link.com for link in cfg.links],
        inertia=[link.inertia for link in cfg.links],
        gravity=cfg.gravity.magnitude,
    )


def _param_twins(cfg: ArmConfig) -> tuple[list[FunctionSpec], list[tuple[ca.SX, Port]]]:
    """The parametric twin of every dynamics function, for plants that differ from the model, and
    the symbols and ports of its parameters."""
    n = cfg.n
    ports = PARAM_PORTS[cfg.model]
    psyms = [(ca.SX.sym(name, n, size), Port(name, n, size, unit, doc)) for name, size, unit, doc in ports]
    by_name = {port.name: sym for sym, port in psyms}
    symbolic: Params | list[spatial.LinkParams]
    if cfg.chain is not None:
        mass, com, inertia = by_name["mass"], by_name["com"], by_name["inertia"]
        symbolic = [
            spatial.LinkParams(
                mass[i],
                (com[i, 0], com[i, 1], com[i, 2]),
                (inertia[i, 0], inertia[i, 1], inertia[i, 2], inertia[i, 3], inertia[i, 4], inertia[i, 5]),
            )
            for i in range(n)
        ]
    else:
        symbolic = Params(
            mass=[by_name["mass"][i] for i in range(n)],
            length=[by_name["length"][i] for i in range(n)],
            com=[by_name["com"][i] for i in range(n)],
            inertia=[by_name["inertia"][i] for i in range(n)],
            gravity=cfg.gravity.magnitude,
        )
    armature = by_name["armature"]
    param_specs, _ = _dynamics_functions(
        cfg,
        symbolic,
        [armature[i] for i in range(n)],
        psyms,
        "_param",
        " The physical parameters are runtime arguments.",
    )
    return param_specs, psyms


def dynamics_functions(cfg: ArmConfig) -> list[FunctionSpec]:
    """The arm's dynamics functions and their `_param` twins, exactly as `build` derives them,
    without the controller design (for the checks of the dynamics alone)."""
    specs, _ = _dynamics_functions(cfg, _nominal(cfg), list(cfg.armature), [], "", "")
    return specs + _param_twins(cfg)[0]


def build(cfg: ArmConfig) -> Design:
    """Derive the arm's dynamics and controllers as named casadi.Functions."""
    n = cfg.n
    ctl = cfg.controller
    a = control.error_system(ctl.kp, ctl.kv)

    nominal = _nominal(cfg)
    specs, dyn = _dynamics_functions(cfg, nominal, list(cfg.armature), [], "", "")
    check_mass_matrix(cfg, next(s.function for s in specs if s.function.name() == "mass_matrix"))

    # The H∞ design: β*, γ*, and the r (or Q scale) of the chosen mode; the Q-scale search keeps
    # to the scales whose sampled loop allows the control period.
    dyn_functions = {s.function.name(): s.function for s in specs}

    def period_of(p: np.ndarray, r: float, extra: list[list[float]]) -> float:
        mm, g = dyn_functions["mass_matrix"], dyn_functions["gravity"]
        return analyse(mm, g, ctl.kp, ctl.kv, p, r, extra, cfg.limits).max_period

    cert, q_used, p = hinf.design(
        cfg.source,
        cfg.hinf,
        mass_matrix=next(s.function for s in specs if s.function.name() == "mass_matrix"),
        n=n,
        limits=cfg.limits,
        kp=ctl.kp,
        kv=ctl.kv,
        q0=ctl.q,
        w=ctl.w,
        r_file=ctl.r,
        r_given=ctl.r_given,
        max_period=period_of,
    )

    # Controllers, on the nominal model: every law of control.LAWS from every derivation the model
    # has (the cheapest is shipped).
    sig = control.signals(dyn.q, dyn.qd)
    gains = control.gain_symbols(n)
    design_inputs = [
        (getattr(gains, d.name), Port(d.name, n if d.square else 1, n if d.square else 1, d.unit, d.doc))
        for d in control.DESIGN_PORTS
    ]

    def law_functions(model: dynamics.Dynamics) -> list[FunctionSpec]:
        out = []
        derivations = dynamics.derivations(cfg, model)
        for law in control.LAWS:
            inputs = [(sig.of(x), Port(x.name, n, 1, x.unit, x.doc)) for x in law.inputs] + design_inputs
            port = Port(law.output.name, n, 1, law.output.unit, law.output.doc)
            options = {d.label: (law.torque(d, sig, gains), d.how) for d in derivations}
            if len(options) == 1:
                out.append(_function(law.name, law.doc, inputs, [(next(iter(options.values()))[0], port)]))
            else:
                out.append(_cheapest(law.name, law.doc, inputs, port, options))
        return out

    specs.extend(law_functions(dyn))
    # In MDH frames, the laws share no kinematics with the plant's `_param` twins (URDF frames) in
    # the closed loop's graph: the laws on the URDF-framed nominal model are its other candidate.
    urdf_laws: list[FunctionSpec] = []
    if dyn.framing is not None and dyn.framing.chosen == "mdh":
        assert cfg.chain is not None and not isinstance(nominal, Params)
        tau = ca.SX.sym("tau", n)
        urdf_dyn = dynamics.urdf_arm(cfg, nominal, list(cfg.armature), dyn.q, dyn.qd, dyn.qdd, tau, force="urdf")
        urdf_laws = law_functions(urdf_dyn)

    # The parametric twin of every dynamics function, for plants that differ from the model.
    param_specs, psyms = _param_twins(cfg)
    specs.extend(param_specs)
    named = {s.function.name(): s.function for s in specs}
    shipped = {s.function.name(): s for s in specs}
    closed = closed_loop_functions(n, shipped, design_inputs, psyms)
    if urdf_laws:
        others = closed_loop_functions(n, shipped | {s.function.name(): s for s in urdf_laws}, design_inputs, psyms)
        closed = [_framing_choice(a, b) for a, b in zip(closed, others, strict=True)]
    specs.extend(closed)

    def at(r: float) -> Sampling:
        return analyse(named["mass_matrix"], named["gravity"], ctl.kp, ctl.kv, p, r, [cert.maximiser], cfg.limits)

    sampling = at(cert.r)
    if cfg.hinf.control_period is not None:
        check_control_period(cfg, cert, sampling, at)
    elif not (np.isfinite(sampling.max_period) and sampling.max_period > 0.0):
        raise hinf.DesignError(
            f"{cfg.source}: controller.r: the designed loop (r = {cert.r:.6g}) is stable at no control period: its "
            f"fastest rate is {sampling.fastest_rate:.3g} 1/s (the H∞ input on links this light); set "
            "hinf.control_period to the period the arm runs at, and the design states the r it needs"
        )
    return Design(
        config=cfg, a=a, q=q_used, p=p, certificate=cert, sampling=sampling, functions=specs, framing=dyn.framing
    )
