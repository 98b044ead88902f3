"""The intermediate representation (IR): one deterministic JSON document per arm.

Functions are straight-line instruction lists in SSA form: every instruction defines a fresh
temporary, ops have stable names (never CasADi's numeric op codes), and inputs and outputs carry
names, shapes and units. Keys are sorted, there are no timestamps, and `input_hash` is a SHA-256
of the canonical arm description, so the same config gives the same bytes on every machine.
"""

from __future__ import annotations

import hashlib
import json
from typing import Any

import casadi as ca
import numpy as np

from . import facts
from .config import ArmConfig
from .functions import BENCHMARKED, DOUBLE_ONLY, LANES, PARAM_PORTS, Design, FunctionSpec, Port, nominal_parameters
from .hinf import Certificate
from .model import angle_offset
from .spatial.joints import REVOLUTE
from .ssa import IRError, finite, instructions, op_counts

SCHEMA_VERSION = facts.SCHEMA_VERSION  # shared with codegen: design/facts.toml


def casadi_version() -> str:
    """The CasADi version the IR records (and hashes)."""
    return str(ca.__version__)  # type: ignore[attr-defined]  # not in casadi's stubs


def _port(port: Port, sparsity: ca.Sparsity | None = None) -> dict[str, Any]:
    d = {"name": port.name, "shape": [port.rows, port.cols], "unit": port.unit, "doc": port.doc}
    if sparsity is not None and not sparsity.is_dense():
        raise IRError(f"port {port.name} is not dense")
    return d


def function_ir(spec: FunctionSpec) -> dict[str, Any]:
    f = spec.function
    for i, port in enumerate(spec.inputs):
        if (f.size1_in(i), f.size2_in(i)) != (port.rows, port.cols):
            raise IRError(f"function {f.name()}: input {port.name} has shape {f.size_in(i)}")
    for i, port in enumerate(spec.outputs):
        if not f.sparsity_out(i).is_dense() or (f.size1_out(i), f.size2_out(i)) != (port.rows, port.cols):
            raise IRError(f"function {f.name()}: output {port.name} must be dense {port.rows}x{port.cols}")
    instrs = instructions(f)
    counts = op_counts(instrs)
    extra: dict[str, Any] = {"alternatives": dict(sorted(spec.alternatives.items()))} if spec.alternatives else {}
    return {
        **extra,
        "name": f.name(),
        "doc": spec.doc,
        "inputs": [_port(p) for p in spec.inputs],
        "outputs": [_port(p) for p in spec.outputs],
        "benchmark": f.name() in BENCHMARKED,
        "lanes": f.name() in LANES,
        "single": f.name() not in DOUBLE_ONLY,
        "op_count": sum(counts.values()),
        "op_counts": counts,
        "instructions": instrs,
    }


def _matrix(m: np.ndarray) -> list[list[float]]:
    return [[finite(x) for x in row] for row in np.atleast_2d(m)]


def canonical_json(doc: object) -> str:
    return json.dumps(doc, sort_keys=True, ensure_ascii=False, separators=(",", ":"), allow_nan=False)


def input_hash(raw_config: dict[str, Any]) -> str:
    """SHA-256 over the canonical arm description, the schema version and the CasADi version."""
    payload = canonical_json({"config": raw_config, "schema_version": SCHEMA_VERSION, "casadi": casadi_version()})
    return hashlib.sha256(payload.encode("utf-8")).hexdigest()


def build_ir(design: Design, source: str) -> dict[str, Any]:
    cfg = design.config
    ctl = cfg.controller
    doc: dict[str, Any] = {
        "schema_version": SCHEMA_VERSION,
        "generator": {"name": "hinfgen-design", "casadi": casadi_version()},
        "source": source,
        "input_hash": input_hash(cfg.raw),
        "arm": arm_ir(cfg),
        "constants": {
            "kp": _matrix(ctl.kp),
            "kv": _matrix(ctl.kv),
            "q": _matrix(design.q),
            "w": _matrix(ctl.w),
            "r": finite(design.certificate.r),
            "p": _matrix(design.p),
        },
        "certificate": certificate_ir(design.certificate),
        "sampling": {
            "fastest_rate": finite(design.sampling.fastest_rate),
            "fastest_at": [finite(x) for x in design.sampling.fastest_at],
            "max_period": finite(design.sampling.max_period),
            "max_period_at": [finite(x) for x in design.sampling.max_period_at],
            "rk4_step": finite(design.sampling.rk4_step),
        },
        "functions": [function_ir(s) for s in design.functions],
    }
    doc["model_hash"] = model_hash(doc)
    doc["exports"] = exports_ir(doc)
    return doc


def model_hash(doc: dict[str, Any]) -> str:
    """SHA-256 over what compiled code depends on: the arm (its joints, parameters, limits and
    URDF) and every function's graph, with the schema and CasADi versions. The controller design
    is a runtime argument of the laws, so a change to `[controller]` or `[hinf]` leaves it alone."""
    payload = canonical_json(
        {
            "arm": doc["arm"],
            "functions": doc["functions"],
            "schema_version": SCHEMA_VERSION,
            "casadi": casadi_version(),
        }
    )
    return hashlib.sha256(payload.encode("utf-8")).hexdigest()


_NEG_INF = "-inf"  # an exported f64 of -infinity (JSON has none; codegen reads the string)

PAPER = '"Tracking control of robots using Global H∞ robust control"'
ASSUMPTIONS = "Assumes the plant has the controller's M, C and G, w in L2 and zero initial error."


def _export(
    name: str, type_: str, value: Any, doc: list[str], unit: str = "", trait_doc: str | None = None
) -> dict[str, Any]:
    """One constant of the generated module: `type_` (f64, bool, usize or str) of the shape of
    `value` (a scalar, a list or a list of rows; in an f64 value None is +infinity and the string
    "-inf" is -infinity), its doc lines
    (which quote `unit`, "" if it has none) and, for an item of the `Arm` trait, the trait's doc."""
    if not isinstance(value, list):
        shape = []
    elif value and isinstance(value[0], list):
        shape = [len(value), len(value[0])]
    else:
        shape = [len(value)]
    out: dict[str, Any] = {"name": name, "type": type_, "shape": shape, "value": value, "doc": doc, "unit": unit}
    if trait_doc is not None:
        out["trait_doc"] = trait_doc
    return out


def exports_ir(doc: dict[str, Any]) -> list[dict[str, Any]]:
    """The generated module's constants, in order, read off the IR's other sections (so each
    number is the one they record). codegen prints them as they are: design/ decides their
    names, types, docs and units, and which are items of the `Arm` trait."""
    arm, ctl, cert, smp = doc["arm"], doc["constants"], doc["certificate"], doc["sampling"]
    joints = arm["joints"]
    out = [
        _export(
            "NAME",
            "str",
            arm["name"],
            ["The arm's name (its arm file's stem)."],
            trait_doc="The arm's name (its arm file's stem).",
        ),
        _export("N", "usize", arm["n"], ["Number of joints."]),
        _export(
            "MODEL_HASH",
            "str",
            doc["model_hash"],
            [
                "SHA-256 of the model this module was generated from: the arm and every function's graph, not the",
                "controller design (the IR's `model_hash`). A program that reads a design from the IR checks it.",
            ],
            trait_doc="SHA-256 of the model this arm's code was generated from (the IR's `model_hash`).",
        ),
        _export(
            "JOINTS",
            "str",
            [j["name"] for j in joints],
            ["The joints' names, in chain order."],
            trait_doc="The joints' names, in chain order.",
        ),
    ]
    for p in arm["parameters"]:
        nominal = [row[0] for row in p["nominal"]] if p["size"] == 1 else p["nominal"]
        out.append(_export(p["name"].upper(), "f64", nominal, [f"Nominal {p['doc']} (unit {p['unit']})."], p["unit"]))
    out += [
        _export(
            "EFFORT",
            "f64",
            [j["effort"] for j in joints],
            ["Torque limit of each joint (unit N m); infinite where the arm file sets none."],
            "N m",
            "Torque limit of each joint [N m]; infinite where the arm file sets none.",
        ),
        _export(
            "Q_MIN",
            "f64",
            [_NEG_INF if j.get("lower") is None else j["lower"] for j in joints],
            [
                "Lower position limit of each joint from the URDF (unit rad, m for a prismatic joint); -infinity",
                "where it gives none (a planar arm, a continuous joint, an empty range).",
            ],
            "rad",
            "Lower position limit of each joint [rad or m]; −∞ where the arm gives none.",
        ),
        _export(
            "Q_MAX",
            "f64",
            [j.get("upper") for j in joints],
            [
                "Upper position limit of each joint from the URDF (unit rad, m for a prismatic joint); infinity",
                "where it gives none (a planar arm, a continuous joint, an empty range).",
            ],
            "rad",
            "Upper position limit of each joint [rad or m]; ∞ where the arm gives none.",
        ),
        _export(
            "QD_MAX",
            "f64",
            [j.get("velocity") for j in joints],
            [
                "Velocity limit of each joint from the URDF (unit rad/s, m/s for a prismatic joint); infinity",
                "where it gives none (a planar arm, a URDF velocity of 0).",
            ],
            "rad/s",
            "Velocity limit of each joint [rad/s or m/s]; ∞ where the arm gives none.",
        ),
        _export(
            "DAMPING",
            "f64",
            [j.get("damping") or 0.0 for j in joints],
            ["Viscous friction of each joint from the URDF's `<dynamics damping>` (unit N m s/rad); 0 where none."],
            "N m s/rad",
            "Viscous friction of each joint [N m s/rad], from a URDF's `<dynamics damping>`; 0 where none.",
        ),
        _export(
            "FRICTION",
            "f64",
            [j.get("friction") or 0.0 for j in joints],
            ["Coulomb friction of each joint from the URDF's `<dynamics friction>` (unit N m); 0 where none."],
            "N m",
            "Coulomb friction of each joint [N m], from a URDF's `<dynamics friction>`; 0 where none.",
        ),
        _export(
            "GRAVITY",
            "f64",
            arm["gravity"]["magnitude"],
            ["Gravitational acceleration of the model (unit m/s^2)."],
            "m/s^2",
            "Gravitational acceleration of the model [m/s²].",
        ),
        _export(
            "REACH",
            "f64",
            arm["reach"],
            ["An upper bound on the distance from the first joint to any centre of mass (unit m)."],
            "m",
            "An upper bound on the distance from the first joint to any centre of mass [m].",
        ),
        _export(
            "RELATIVE_ANGLES",
            "bool",
            arm["angles"] == "relative",
            ["Whether q are relative joint angles (true) or absolute link angles (false)."],
            trait_doc="Whether q are relative joint angles (absolute link angles otherwise).",
        ),
    ]
    if "angle_offset" in arm:
        reference = arm["gravity"]["reference"]
        out.append(
            _export(
                "ANGLE_OFFSET",
                "f64",
                arm["angle_offset"],
                [
                    f"Angle zero points {reference}: a point at distance d along a link at absolute angle θ",
                    "sits at height d cos(θ + ANGLE_OFFSET) (unit rad).",
                ],
                "rad",
            )
        )
    if cert["resolution"] is not None:
        how = f"{cert['method']} ({cert['resolution']} points per free angle)."
    elif cert["starts"] is not None:
        how = f"{cert['method']} ({cert['starts']} starts)."
    else:
        how = f"{cert['method']}."
    out += [
        _export(
            "KP", "f64", ctl["kp"], ["Position gain K_p of eq. (7), symmetric positive definite (unit 1/s^2)."], "1/s^2"
        ),
        _export(
            "KV", "f64", ctl["kv"], ["Velocity gain K_v of eq. (7), symmetric positive definite (unit 1/s)."], "1/s"
        ),
        _export("Q", "f64", ctl["q"], ["Lyapunov weight Q (2n x 2n) in P A + A^T P = -Q."]),
        _export("W", "f64", ctl["w"], ["Performance weight W on x = [e; ed] in z = [W x; sqrt(r) u]."]),
        _export(
            "R",
            "f64",
            ctl["r"],
            [
                "Control weight r of the H-infinity law: u = (1/r) M(q)^-1 (P21 e + P22 ed).",
                "r = 1 is the paper's eq. (8) exactly; smaller r gives a stronger auxiliary input.",
            ],
            trait_doc="Control weight r of the H-infinity law the generated `hinf_*` functions use.",
        ),
        _export(
            "P", "f64", ctl["p"], ["Lyapunov matrix P: the solution of P A + A^T P = -Q, A = [[0, I], [-K_p, -K_v]]."]
        ),
        _export("P21", "f64", [row[: arm["n"]] for row in ctl["p"][arm["n"] :]], ["Block P21 (lower left) of P."]),
        _export("P22", "f64", [row[arm["n"] :] for row in ctl["p"][arm["n"] :]], ["Block P22 (lower right) of P."]),
        _export(
            "BETA_STAR",
            "f64",
            cert["beta_star"],
            [
                "beta* = sup_q lambda_max(R P2^T M(q)^-2 P2 R), R = (Q - W^T W)^(-1/2), P2 = [P21 P22].",
                f"Computed by {how}",
            ],
            trait_doc=f"β* of the certificate (docs/hinf.md, after {PAPER}).",
        ),
        _export(
            "BETA_STAR_AT",
            "f64",
            cert["maximiser"],
            ["The configuration where BETA_STAR is attained (unit rad)."],
            "rad",
            "The configuration where β* is attained [rad].",
        ),
        _export(
            "GAMMA_STAR",
            "f64",
            cert["gamma_star"],
            [
                "Certified L2 gain of the H-infinity law (9) from w to z = [W x; sqrt(r) u], x = [e; ed]:",
                "gamma* = (1/r + 1/beta*)^(-1/2), so that int |z|^2 dt <= gamma*^2 int |w|^2 dt (units: rad and",
                f"rad/s of error per N m of disturbance). {ASSUMPTIONS}",
            ],
            trait_doc="Certified L2 gain of the H∞ law at r = `R`.",
        ),
        _export(
            "GAMMA_CTC_STAR",
            "f64",
            cert["gamma_ctc_star"],
            [
                "The same storage function's L2-gain bound for computed torque (7) alone (u = 0):",
                f"gamma_ctc* = sqrt(beta*). {ASSUMPTIONS}",
            ],
            trait_doc="Certified L2 gain of computed torque alone.",
        ),
        _export(
            "FASTEST_RATE",
            "f64",
            smp["fastest_rate"],
            [
                "Fastest rate of the linearised error system with the H-infinity law, max over the sampled q "
                "(unit 1/s).",
            ],
            "1/s",
        ),
        _export(
            "MAX_CONTROL_PERIOD",
            "f64",
            smp["max_period"],
            [
                "The longest zero-order-hold control period for which the sampled error system is stable at",
                "every sampled configuration (unit s). Sampling slower than this makes the loop unstable.",
            ],
            "s",
            "The longest stable zero-order-hold control period of the designed loop [s].",
        ),
        _export(
            "MAX_CONTROL_PERIOD_AT",
            "f64",
            smp["max_period_at"],
            ["The configuration that limits MAX_CONTROL_PERIOD (unit rad)."],
            "rad",
            "The configuration that limits it [rad].",
        ),
        _export(
            "RK4_STEP_MAX",
            "f64",
            smp["rk4_step"],
            ["The largest RK4 step that keeps the fastest mode stable (unit s); accuracy may need less."],
            "s",
        ),
    ]
    return out


def reach(cfg: ArmConfig) -> float:
    """An upper bound on the distance from the first joint to any centre of mass [m]: the scale of
    the arm's lever arms, from which tests and samples size gravity torques."""
    if cfg.chain is None:
        return float(sum(lk.length for lk in cfg.links))
    joints = cfg.chain.joints
    lever = sum(float(np.linalg.norm(j.translation)) for j in joints[1:])
    return lever + max(float(np.linalg.norm(j.com)) for j in joints)


def arm_ir(cfg: ArmConfig) -> dict[str, Any]:
    nominal = nominal_parameters(cfg)
    gravity: dict[str, Any] = {"magnitude": finite(cfg.gravity.magnitude)}
    arm: dict[str, Any] = {
        "name": cfg.name,
        "n": cfg.n,
        "model": cfg.model,
        "angles": cfg.angles,
        "gravity": gravity,
        "reach": finite(reach(cfg)),
        "parameters": [
            {"name": name, "size": size, "unit": unit, "doc": doc, "nominal": _matrix(nominal[name])}
            for name, size, unit, doc in PARAM_PORTS[cfg.model]
        ],
    }
    if cfg.chain is None:
        gravity["reference"] = cfg.gravity.reference
        arm["angle_offset"] = finite(angle_offset(cfg.gravity.reference))
        arm["joints"] = [
            {"name": f"joint{i + 1}", "kind": REVOLUTE.kind, "effort": None if lk.effort is None else finite(lk.effort)}
            for i, lk in enumerate(cfg.links)
        ]
    else:
        ch = cfg.chain
        gravity["vector"] = [finite(x) for x in cfg.gravity_vector]
        arm["urdf"] = {
            "file": cfg.raw["urdf"],
            "sha256": ch.sha256,
            "base_link": ch.base_link,
            "tip_link": ch.tip_link,
            "locked_joints": {k: finite(v) for k, v in ch.locked},
            "snapped_rotation_entries": ch.snapped,
        }
        arm["joints"] = [
            {
                "name": j.name,
                "kind": j.kind,
                "effort": None if j.effort is None else finite(j.effort),
                "lower": None if j.lower is None else finite(j.lower),
                "upper": None if j.upper is None else finite(j.upper),
                "velocity": None if j.velocity is None else finite(j.velocity),
                "damping": finite(j.damping),
                "friction": finite(j.friction),
            }
            for j in ch.joints
        ]
    return arm


def certificate_ir(c: Certificate) -> dict[str, Any]:
    return {
        "beta_star": finite(c.beta_star),
        "gamma_star": finite(c.gamma_star),
        "gamma_ctc_star": finite(c.gamma_ctc_star),
        "r": finite(c.r),
        "q_scale": finite(c.q_scale),
        "method": c.method,
        "resolution": c.resolution,
        "starts": c.starts,
        "maximiser": [finite(x) for x in c.maximiser],
    }


def dumps(doc: object) -> str:
    """The committed byte form: sorted keys, one instruction per line, trailing newline."""
    return _dump(doc, 0) + "\n"


def _dump(value: Any, depth: int) -> str:
    # Objects and lists of containers are broken over lines; leaves (instructions, shapes,
    # matrix rows) stay on one line each, which keeps the files reviewable and diffs small.
    pad, inner = " " * depth, " " * (depth + 1)
    if isinstance(value, dict) and any(isinstance(v, dict) or _is_nested(v) for v in value.values()):
        items = [f"{inner}{json.dumps(k)}: {_dump(value[k], depth + 1)}" for k in sorted(value)]
        return "{\n" + ",\n".join(items) + "\n" + pad + "}"
    if _is_nested(value):
        items = [f"{inner}{_dump(v, depth + 1)}" for v in value]
        return "[\n" + ",\n".join(items) + "\n" + pad + "]"
    return json.dumps(value, sort_keys=True, ensure_ascii=False, separators=(", ", ": "), allow_nan=False)


def _is_nested(value: object) -> bool:
    """A non-empty list of objects or of lists."""
    return isinstance(value, list) and bool(value) and all(isinstance(v, (dict, list)) for v in value)
