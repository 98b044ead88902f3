"""The intermediate representation (IR): one deterministic JSON document per arm.

Functions are straight-line instruction lists in SSA form: every instruction defines a fresh
temporary, ops have stable names (never CasADi's numeric op codes), and inputs and outputs carry
names, shapes and units. Keys are sorted, there are no timestamps, and `input_hash` is a SHA-256
of the canonical arm description, so the same config gives the same bytes on every machine.
"""

from __future__ import annotations

import hashlib
import json
from collections import Counter
from typing import Any

import casadi as ca
import numpy as np

from . import facts
from .config import ArmConfig
from .functions import BENCHMARKED, PARAM_PORTS, Design, FunctionSpec, Port, nominal_parameters
from .hinf import Certificate
from .model import angle_offset

SCHEMA_VERSION = facts.SCHEMA_VERSION  # shared with codegen: design/facts.toml

# CasADi op code -> (stable name, arity). Only these appear in the IR; codegen prints each.
UNARY = {
    ca.OP_NEG: "neg",
    ca.OP_SQ: "sq",
    ca.OP_TWICE: "twice",
    ca.OP_INV: "inv",
    ca.OP_SQRT: "sqrt",
    ca.OP_SIN: "sin",
    ca.OP_COS: "cos",
    ca.OP_TAN: "tan",
    ca.OP_ASIN: "asin",
    ca.OP_ACOS: "acos",
    ca.OP_ATAN: "atan",
    ca.OP_EXP: "exp",
    ca.OP_LOG: "log",
    ca.OP_FABS: "abs",
    ca.OP_SINH: "sinh",
    ca.OP_COSH: "cosh",
    ca.OP_TANH: "tanh",
    ca.OP_ASSIGN: "copy",
}
BINARY = {
    ca.OP_ADD: "add",
    ca.OP_SUB: "sub",
    ca.OP_MUL: "mul",
    ca.OP_DIV: "div",
    ca.OP_POW: "pow",
    ca.OP_CONSTPOW: "pow",
    ca.OP_ATAN2: "atan2",
    ca.OP_FMIN: "min",
    ca.OP_FMAX: "max",
}


class IRError(ValueError):
    pass


def casadi_version() -> str:
    """The CasADi version the IR records (and hashes)."""
    return str(ca.__version__)  # type: ignore[attr-defined]  # not in casadi's stubs


def _float(x: Any) -> float:
    v = float(x)
    if not np.isfinite(v):
        raise IRError(f"non-finite constant {v} in the graph")
    return v + 0.0  # normalise -0.0 to 0.0 so the bytes do not depend on how a zero arose


def instructions(f: ca.Function) -> list[dict[str, Any]]:
    """The SX function's algorithm as SSA instructions over temporaries 0, 1, 2, ..."""
    slot: dict[int, int] = {}  # CasADi work-vector slot -> current temporary
    out: list[dict[str, Any]] = []
    next_tmp = 0

    def define(w: int) -> int:
        nonlocal next_tmp
        slot[w] = next_tmp
        next_tmp += 1
        return slot[w]

    written: set[tuple[int, int]] = set()
    for k in range(f.n_instructions()):
        op = f.instruction_id(k)
        ins, outs = f.instruction_input(k), f.instruction_output(k)
        if op == ca.OP_INPUT:
            out.append({"op": "input", "input": ins[0], "nz": ins[1], "out": define(outs[0])})
        elif op == ca.OP_OUTPUT:
            out.append({"op": "output", "output": outs[0], "nz": outs[1], "arg": slot[ins[0]]})
            written.add((outs[0], outs[1]))
        elif op == ca.OP_CONST:
            out.append({"op": "const", "value": _float(f.instruction_constant(k)), "out": define(outs[0])})
        elif op in UNARY:
            args = [slot[ins[0]]]
            out.append({"op": UNARY[op], "args": args, "out": define(outs[0])})
        elif op in BINARY:
            args = [slot[ins[0]], slot[ins[1]]]
            out.append({"op": BINARY[op], "args": args, "out": define(outs[0])})
        else:
            raise IRError(f"function {f.name()}: CasADi op code {op} has no IR op name")
    # Output nonzeros that CasADi never writes are structural zeros (or a function with no
    # instructions for them): the IR's outputs are always dense, so write them explicitly.
    for i in range(f.n_out()):
        for nz in range(f.sparsity_out(i).nnz()):
            if (i, nz) not in written:
                t = next_tmp
                next_tmp += 1
                out.append({"op": "const", "value": 0.0, "out": t})
                out.append({"op": "output", "output": i, "nz": nz, "arg": t})
    return out


def op_counts(instrs: list[dict[str, Any]]) -> dict[str, int]:
    """Arithmetic operations by name (inputs, outputs, constants and copies are not counted)."""
    c = Counter(i["op"] for i in instrs if i["op"] not in ("input", "output", "const", "copy"))
    return dict(sorted(c.items()))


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
        "op_count": sum(counts.values()),
        "op_counts": counts,
        "instructions": instrs,
    }


def _matrix(m: np.ndarray) -> list[list[float]]:
    return [[_float(x) for x in row] for row in np.atleast_2d(m)]


def canonical_json(doc: object) -> str:
    return json.dumps(doc, sort_keys=True, ensure_ascii=False, separators=(",", ":"), allow_nan=False)


def input_hash(raw_config: dict[str, Any]) -> str:
    """SHA-256 over the canonical arm description, the schema version and the CasADi version."""
    payload = canonical_json({"config": raw_config, "schema_version": SCHEMA_VERSION, "casadi": casadi_version()})
    return hashlib.sha256(payload.encode("utf-8")).hexdigest()


def build_ir(design: Design, source: str) -> dict[str, Any]:
    cfg = design.config
    ctl = cfg.controller
    return {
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
            "r": _float(design.certificate.r),
            "p": _matrix(design.p),
        },
        "certificate": certificate_ir(design.certificate),
        "sampling": {
            "fastest_rate": _float(design.sampling.fastest_rate),
            "fastest_at": [_float(x) for x in design.sampling.fastest_at],
            "max_period": _float(design.sampling.max_period),
            "max_period_at": [_float(x) for x in design.sampling.max_period_at],
            "rk4_step": _float(design.sampling.rk4_step),
        },
        "functions": [function_ir(s) for s in design.functions],
    }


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
    gravity: dict[str, Any] = {"magnitude": _float(cfg.gravity.magnitude)}
    arm: dict[str, Any] = {
        "name": cfg.name,
        "n": cfg.n,
        "model": cfg.model,
        "angles": cfg.angles,
        "gravity": gravity,
        "reach": _float(reach(cfg)),
        "parameters": [
            {"name": name, "size": size, "unit": unit, "doc": doc, "nominal": _matrix(nominal[name])}
            for name, size, unit, doc in PARAM_PORTS[cfg.model]
        ],
    }
    if cfg.chain is None:
        gravity["reference"] = cfg.gravity.reference
        arm["angle_offset"] = _float(angle_offset(cfg.gravity.reference))
        arm["joints"] = [
            {"name": f"joint{i + 1}", "kind": "revolute", "effort": None if lk.effort is None else _float(lk.effort)}
            for i, lk in enumerate(cfg.links)
        ]
    else:
        ch = cfg.chain
        gravity["vector"] = [_float(x) for x in cfg.gravity_vector]
        arm["urdf"] = {
            "file": cfg.raw["urdf"],
            "sha256": ch.sha256,
            "base_link": ch.base_link,
            "tip_link": ch.tip_link,
            "locked_joints": {k: _float(v) for k, v in ch.locked},
            "snapped_rotation_entries": ch.snapped,
        }
        arm["joints"] = [
            {
                "name": j.name,
                "kind": j.kind,
                "effort": None if j.effort is None else _float(j.effort),
                "lower": None if j.lower is None else _float(j.lower),
                "upper": None if j.upper is None else _float(j.upper),
                "velocity": None if j.velocity is None else _float(j.velocity),
                "damping": _float(j.damping),
                "friction": _float(j.friction),
            }
            for j in ch.joints
        ]
    return arm


def certificate_ir(c: Certificate) -> dict[str, Any]:
    return {
        "beta_star": _float(c.beta_star),
        "gamma_star": _float(c.gamma_star),
        "gamma_ctc_star": _float(c.gamma_ctc_star),
        "r": _float(c.r),
        "q_scale": _float(c.q_scale),
        "method": c.method,
        "resolution": c.resolution,
        "starts": c.starts,
        "maximiser": [_float(x) for x in c.maximiser],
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
