"""The printer-coverage fixture: one IR function that uses every op the IR defines.

codegen renders it in a snapshot test and compiles it into a numeric test against the CasADi
values stored beside it, so every op's Rust spelling (argument order included) is checked.
"""

from __future__ import annotations

from typing import Any

import casadi as ca
import numpy as np

from . import ir, ssa
from .functions import FunctionSpec, Port


def coverage_spec() -> FunctionSpec:
    x = ca.SX.sym("x", 3)
    a, b, c = x[0], x[1], x[2]  # sampled in (0.1, 0.9): inside every op's domain
    terms = [
        -a,
        a * a,
        2 * a,
        ca.inv(a),
        ca.sqrt(a),
        ca.sin(a),
        ca.cos(a),
        ca.tan(a),
        ca.asin(a),
        ca.acos(a),
        ca.atan(a),
        ca.exp(a),
        ca.log(a),
        ca.fabs(a - b),
        ca.sinh(a),
        ca.cosh(a),
        ca.tanh(a),
        a + b,
        a - b,
        a * b,
        a / b,
        a**b,
        a**2.5,
        ca.atan2(a, b),
        ca.fmin(a, b),
        ca.fmax(a, b),
        a <= b,
    ]
    out = ca.vertcat(*terms, c)
    y = ca.SX.sym("y", 2, 2)
    f = ca.Function(
        "coverage", [x, y], [out, ca.densify(y.T * a), ca.sum1(ca.sum2(y))], ["x", "y"], ["ops", "yt", "total"]
    )
    return FunctionSpec(
        f,
        "Every op of the IR on x[0] and x[1], then x[2]; also a matrix input, a matrix and a scalar output.",
        (Port("x", 3, 1, "-", "operands in (0.1, 0.9)"), Port("y", 2, 2, "-", "a matrix input")),
        (
            Port("ops", len(terms) + 1, 1, "-", "one entry per op"),
            Port("yt", 2, 2, "-", "x[0] y^T"),
            Port("total", 1, 1, "-", "sum of y"),
        ),
    )


def coverage_ir() -> tuple[dict[str, Any], dict[str, Any]]:
    spec = coverage_spec()
    fn = ir.function_ir(spec)
    used = {i["op"] for i in fn["instructions"]}
    missing = (set(ssa.UNARY.values()) | set(ssa.BINARY.values())) - used - {"copy"}
    if missing:
        raise AssertionError(f"coverage fixture misses ops {sorted(missing)}")
    doc = {
        "schema_version": ir.SCHEMA_VERSION,
        "generator": {"name": "hinfgen-design", "casadi": ir.casadi_version()},
        "source": "design/fixtures.py",
        "input_hash": ir.input_hash({"fixture": "printer_coverage"}),
        "functions": [fn],
    }
    rng = np.random.default_rng(20261214)
    samples = []
    for _ in range(20):
        xv, yv = rng.uniform(0.1, 0.9, 3), rng.uniform(-2.0, 2.0, (2, 2))
        res = spec.function(xv, yv)
        samples.append(
            {
                "x": [float(v) for v in xv],
                "y": [float(v) for v in yv.ravel(order="F")],
                "ops": [float(v) for v in np.asarray(res[0]).ravel(order="F")],
                "yt": [float(v) for v in np.asarray(res[1]).ravel(order="F")],
                "total": [float(v) for v in np.asarray(res[2]).ravel(order="F")],
            }
        )
    return doc, {"samples": samples}
