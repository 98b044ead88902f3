"""The design report of one arm (design/ir/<arm>.report.md): inputs, P, β*, γ*, the gain K(q),
and whether the auxiliary term matters. Deterministic: no timestamps, fixed number formats."""

from __future__ import annotations

import numpy as np

from . import hinf, sampling, urdf
from .config import ArmConfig
from .functions import CLOSED_LOOP_LAWS, Design


def _fmt(x: float) -> str:
    return f"{x:.6g}"


def _matrix(m: np.ndarray) -> str:
    rows = ["| " + " | ".join(_fmt(v + 0.0) for v in row) + " |" for row in np.atleast_2d(m)]
    header = "| " + " | ".join(f"c{j + 1}" for j in range(m.shape[1])) + " |"
    return "\n".join([header, "|" + "---|" * m.shape[1], *rows])


def _samples(design: Design, problem: hinf.BetaProblem) -> np.ndarray:
    n = design.config.n
    if n == 1:
        return np.zeros((1, 1))
    if n <= 3:
        return problem.free_to_q(hinf._grid(problem, 360 if n == 2 else 90))
    rng = np.random.default_rng(design.config.hinf.seed)
    return problem.free_to_q(problem.uniform(rng, 4000))


def _inputs(cfg: ArmConfig) -> list[str]:
    """The arm's description, as the report's first lines."""
    if cfg.chain is None:
        return [
            f"- arm file `{cfg.source}`: n = {cfg.n}, {cfg.angles} angles, gravity {_fmt(cfg.gravity.magnitude)} m/s² "
            f"with angle 0 pointing {cfg.gravity.reference}",
            "- links (mass [kg], length [m], com [m], inertia [kg m²]): "
            + "; ".join(
                f"({_fmt(lk.mass)}, {_fmt(lk.length)}, {_fmt(lk.com)}, {_fmt(lk.inertia)})" for lk in cfg.links
            ),
            *(
                [f"- armature [kg m²] on M's diagonal: {', '.join(_fmt(a) for a in cfg.armature)}"]
                if any(cfg.armature)
                else []
            ),
        ]
    ch = cfg.chain
    locked = ", ".join(f"{k} = {_fmt(v)}" for k, v in ch.locked) or "none"
    lines = [
        f"- arm file `{cfg.source}`: URDF `{ch.source}`, chain `{ch.base_link}` .. `{ch.tip_link}`, n = {cfg.n}; "
        f"locked joints: {locked}; gravity {[_fmt(x) for x in cfg.gravity_vector]} m/s² in the base frame",
        *(
            [f"- `lock_off_chain` locked the joints off the chain at 0: {', '.join(ch.off_chain)}"]
            if ch.off_chain
            else []
        ),
        f"- {ch.snapped} constant rotation entries within {urdf.SNAP:g} of 0 or ±1 were snapped to them",
        "",
    ]
    armature = any(cfg.armature)
    head = "| joint | kind | mass [kg] | com [m] | range | velocity | effort | damping | friction |"
    lines += [head + (" armature |" if armature else ""), "|---" * (10 if armature else 9) + "|"]
    for j, a in zip(ch.joints, cfg.armature, strict=True):
        rng = "unlimited" if j.lower is None or j.upper is None else f"[{_fmt(j.lower)}, {_fmt(j.upper)}]"
        lines.append(
            f"| {j.name} | {j.type.label} | {_fmt(j.mass)} | "
            f"({', '.join(_fmt(x) for x in j.com)}) | {rng} | {_effort(j.velocity)} | {_effort(j.effort)} | "
            f"{_fmt(j.damping)} | {_fmt(j.friction)} |" + (f" {_fmt(a)} |" if armature else "")
        )
    lines.append("")
    return lines


def _mdh_table(design: Design) -> list[str]:
    """The MDH table of the arm (design/spatial/mdh.py) and which frames its recursions ran in."""
    fr = design.framing
    if fr is None:
        return []
    ran = "the MDH frames" if fr.chosen == "mdh" else "the URDF's joint frames"
    ops = ", ".join(f"{k} {v}" for k, v in sorted(fr.ops.items()))
    lines = [
        "The MDH table of the arm (modified Denavit–Hartenberg, Khalil and Kleinfinger: placement "
        "Rot_x(α) Trans(a, b, 0) Rot_z(θ) Trans_z(d), then the joint about or along z; gravity "
        f"{[_fmt(x) for x in fr.gravity]} m/s² in its base frame). The numeric recursions run in {ran}, "
        f"the cheaper for inverse dynamics and M after CSE (ops: {ops}).",
        "",
        "| joint | kind | α [rad] | a [m] | b [m] | θ [rad] | d [m] |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in fr.table:
        cells = [r.joint, r.type.label, *(_fmt(x) for x in (r.alpha, r.a, r.b, r.theta, r.d))]
        lines.append("| " + " | ".join(cells) + " |")
    lines.append("")
    return lines


def render(design: Design) -> str:
    s = design.sampling
    period = f"{_fmt(s.max_period)} s" if s.max_period > 0.0 else "none"
    cfg, cert, p = design.config, design.certificate, design.p
    n, ctl = cfg.n, cfg.controller
    mass_matrix = next(s.function for s in design.functions if s.function.name() == "mass_matrix")
    problem = hinf.BetaProblem(mass_matrix, n, cfg.limits)
    qmax = np.array(cert.maximiser)
    home = np.zeros(n)
    minv_max, minv_home = problem.inverse_masses(np.vstack([qmax, home]))
    k_max, k_home = hinf.gain(minv_max, p, cert.r), hinf.gain(minv_home, p, cert.r)

    qs = _samples(design, problem)
    minvs = problem.inverse_masses(np.vstack([qs, qmax]))
    aux_peak = float(np.max(np.linalg.norm(minvs @ p[n:, :], ord=2, axis=(1, 2)))) / cert.r
    ms = np.linalg.inv(minvs)
    ctc_min = float(np.min(np.linalg.norm(ms @ np.hstack([ctl.kp, ctl.kv]), ord=2, axis=(1, 2))))
    ratio = aux_peak / ctc_min
    r_half = cert.beta_star / 3.0  # γ*(r) = γ_ctc*/2  <=>  1/r = 3/β*

    verdict = auxiliary_verdict(
        r=cert.r,
        aux_peak=aux_peak,
        ratio=ratio,
        ctc_min=ctc_min,
        gamma_ctc=cert.gamma_ctc_star,
        gamma=cert.gamma_star,
        r_half=r_half,
    )

    where = ", ".join(_fmt(x) for x in cert.maximiser)
    how = cert.method
    if cert.resolution:
        how += f", {cert.resolution} points per free angle"
    if cert.starts:
        how += f", {cert.starts} starts (seed {cfg.hinf.seed})"
    lam = np.linalg.eigvalsh(p)
    lines = [
        f"# H∞ design report: `{cfg.name}`",
        "",
        f"Generated by `python -m design build {cfg.source}`; do not edit. The mathematics is in `docs/hinf.md`.",
        "",
        "## Inputs",
        "",
        *_inputs(cfg),
        *_mdh_table(design),
        f"- K_p diagonal {[_fmt(x) for x in np.diag(ctl.kp)]} [1/s²], K_v diagonal {[_fmt(x) for x in np.diag(ctl.kv)]}"
        " [1/s]" + ("" if _is_diag(ctl.kp) and _is_diag(ctl.kv) else " (full matrices in the IR)"),
        f"- Q diagonal {[_fmt(x) for x in np.diag(design.q)]}"
        + ("" if _is_diag(design.q) else " (full in the IR)")
        + f", W diagonal {[_fmt(x) for x in np.diag(ctl.w)]}",
        f"- design mode `{cfg.hinf.mode}`; r = {_fmt(cert.r)}; Q scale {_fmt(cert.q_scale)}",
        *[f"- {note}" for note in cert.notes],
        "",
        "## Lyapunov matrix P (P A + Aᵀ P = −Q)",
        "",
        _matrix(p),
        "",
        f"Eigenvalues: {', '.join(_fmt(x) for x in lam)} (all > 0).",
        "",
        "## Certificate",
        "",
        "| quantity | value | meaning |",
        "|---|---|---|",
        f"| β* | {_fmt(cert.beta_star)} | sup_q λ_max(R P₂ᵀ M(q)⁻² P₂ R), R = (Q − WᵀW)^(−1/2) |",
        f"| γ* | {_fmt(cert.gamma_star)} | certified L2 gain w → z = [W x; √r u] of the H∞ law (9) |",
        f"| γ_ctc* | {_fmt(cert.gamma_ctc_star)} | the same storage function's bound for computed torque (7) |",
        f"| r | {_fmt(cert.r)} | control weight; r = 1 is eq. (8) exactly |",
        "",
        f"β* is attained at q = ({where}) rad, found by {how}. Units of γ: (rad, rad/s) of error per N·m of "
        "disturbance. The certificate holds for every q when the plant has the controller's M, C and G, "
        "w ∈ L2, the initial error is zero and no joint torque saturates"
        + (
            f" (the arm file limits the joints to {', '.join(_effort(e) for e in cfg.efforts)} N·m)."
            if any(e is not None for e in cfg.efforts)
            else " (the arm file sets no torque limits)."
        )
        + " It promises nothing for a plant that differs from this model (a payload, mass or inertia errors, "
        "friction beyond what w carries as a bounded disturbance): a study's `[plant]` table simulates one such "
        "plant and its `[uncertainty]` table a Monte Carlo sweep of them, which measure beyond the certificate.",
        "",
        "## Gain K(q) = (1/r) M(q)⁻¹ P₂ (u = K(q) x, x = [e; ė])",
        "",
        f"At the maximising configuration q = ({where}):",
        "",
        _matrix(k_max),
        "",
        "At the home configuration q = 0:",
        "",
        _matrix(k_home),
        "",
        f"Peak auxiliary torque per unit error, sup_q ‖K(q)‖₂ over the sampled configurations: {_fmt(aux_peak)} "
        "N·m per (rad, rad/s).",
        "",
        "## Running the loop: rates, control period, integrator step",
        "",
        "From the error system with the H∞ law linearised at rest (design/sampling.py), over "
        f"{sampling.CONFIGURATIONS} seeded configurations and β*'s maximiser:",
        "",
        "| quantity | value | at q [rad] |",
        "|---|---|---|",
        f"| fastest closed-loop rate | {_fmt(s.fastest_rate)} 1/s | ({', '.join(_fmt(x) for x in s.fastest_at)}) |",
        f"| longest stable zero-order-hold control period | {period} "
        f"| ({', '.join(_fmt(x) for x in s.max_period_at)}) |",
        f"| largest stable RK4 step for the simulation | {_fmt(s.rk4_step)} s | |",
        "",
        (
            f"A digital controller must run faster than every {_fmt(s.max_period)} s (a rate above "
            f"{_fmt(1.0 / s.max_period)} Hz) for the sampled loop to be stable at the worst configuration; "
            "the certificate itself is for the continuous-time law."
            if s.max_period > 0.0
            else "No zero-order-hold control period was found for which the sampled loop is stable at the worst "
            "configuration: only the continuous-time law, which the certificate is for, runs this design."
        ),
        "",
        "## Does the auxiliary term matter?",
        "",
        verdict,
        "",
        *_derivations(design),
    ]
    return "\n".join(lines)


# The derivative functions whose candidate derivations the report lists (design/functions.py).
DERIVATIVES = (
    "inverse_dynamics_dq",
    "inverse_dynamics_dqd",
    "forward_dynamics_dq",
    "forward_dynamics_dqd",
    "mass_matrix_inverse",
    *(f"closed_loop_{law}_jacobian" for law in CLOSED_LOOP_LAWS),
)


def _derivations(design: Design) -> list[str]:
    """The derivatives' candidate derivations and their operations after CSE; the cheapest shipped."""
    rows = []
    for spec in design.functions:
        name = spec.function.name()
        if name not in DERIVATIVES:
            continue
        best = min(spec.alternatives, key=lambda k: (spec.alternatives[k], k))
        cells = ", ".join(f"**{k} {c}**" if k == best else f"{k} {c}" for k, c in sorted(spec.alternatives.items()))
        rows.append(f"| `{name}` | {cells} |")
    return [
        "## Derivatives: the candidate derivations",
        "",
        "Operations after CSE of every derivation measured for each derivative function; the cheapest "
        "(bold) is shipped. `ad_*`: CasADi's AD of that ID or FD graph; `two_c_*`: 2 C(q, q̇) by that "
        "Coriolis derivation; `recursive_cm`, `recursive_cm_base`: the recursive derivative algorithm of Carpentier "
        "and Mansard (2018) in joint frames, in the base frame; "
        "`minv_id_*`: −M⁻¹ ∂ID/∂x at q̈ = FD; `ldlt`: the LDLᵀ solve of M X = I; for "
        "the closed-loop Jacobians `ad` of the fused graph and `chain`, M_p⁻¹ (∂τ/∂x − ∂ID_p/∂x).",
        "",
        "| function | operations per derivation |",
        "|---|---|",
        *rows,
        "",
    ]


# Below these the auxiliary term hardly matters: its gain against the computed-torque feedback,
# and how much it lowers the certified attenuation (γ_ctc*/γ* − 1).
SMALL_GAIN_RATIO = 0.01
SMALL_GAMMA_GAIN = 0.01


def auxiliary_verdict(
    *, r: float, aux_peak: float, ratio: float, ctc_min: float, gamma_ctc: float, gamma: float, r_half: float
) -> str:
    """The report's answer to "does the auxiliary term matter?", from its own numbers: it hardly
    matters only when it is small against the feedback and barely changes γ*."""
    share = (
        f"{_fmt(aux_peak)} N·m per unit error, {_fmt(100 * ratio)} % of the smallest computed-torque "
        f"feedback gain ‖M(q)[K_p K_v]‖ = {_fmt(ctc_min)}"
    )
    factor = gamma_ctc / gamma
    if ratio < SMALL_GAIN_RATIO and factor - 1.0 < SMALL_GAMMA_GAIN:
        return (
            f"For this arm the auxiliary term hardly matters at r = {_fmt(r)}: it adds at most {share}, and it "
            f"improves the certified attenuation only from γ_ctc* = {_fmt(gamma_ctc)} to γ* = {_fmt(gamma)}; r "
            f"must be at most {_fmt(r_half)} to halve γ*."
        )
    if ratio < SMALL_GAIN_RATIO:
        return (
            f"For this arm the auxiliary term is small against the feedback at r = {_fmt(r)}, {share}, yet it "
            f"matters for the certificate: it lowers the certified attenuation {_fmt(factor)}-fold, from "
            f"γ_ctc* = {_fmt(gamma_ctc)} to γ* = {_fmt(gamma)}."
        )
    return (
        f"For this arm the auxiliary term matters at r = {_fmt(r)}: it adds up to {share}, and it lowers the "
        f"certified attenuation {_fmt(factor)}-fold, from γ_ctc* = {_fmt(gamma_ctc)} to γ* = {_fmt(gamma)}."
    )


def _effort(limit: float | None) -> str:
    return "∞" if limit is None else _fmt(limit)


def _is_diag(m: np.ndarray) -> bool:
    return bool(np.all(m == np.diag(np.diag(m))))
