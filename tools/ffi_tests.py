"""The data-driven parts of the C and C++ tests of the C ABI (`make test-ffi`).

From each arm's IR (the functions and their ports) and its reference file (CasADi's values at
seeded states), writes into OUT:

- `reference_c.c`: the reference values as C arrays, row-major as the C ABI takes them, one
  caller per function that unpacks flat inputs into a call of `hinfgen_<arm>_<function>`, and
  per arm the controller checks (defaults, laws, saturation, bad pointers);
- `reference_cpp.cpp`: the same values and checks through the C++ wrapper `hinfgen.hpp`.

Both are compiled against the hand-written harness `ffi/tests/reference_check.h`, which compares
each output with CasADi's by the rule of `check/src/cross_check.rs`. The C ABI and its header are
rendered by codegen; this file is written independently from the IR, so a test failure means the
two disagree.
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
SIGNALS = ["q", "qd", "q_ref", "qd_ref", "qdd_ref"]


def literal(x: float) -> str:
    if math.isinf(x):
        return "INFINITY" if x > 0 else "-INFINITY"
    return repr(float(x))


def row_major(values: list[float], shape: list[int]) -> list[float]:
    """The IR's column-major values of a `shape` port, row-major."""
    rows, cols = shape
    return [values[j * rows + i] for i in range(rows) for j in range(cols)]


def camel(name: str) -> str:
    return "".join(part.capitalize() for part in name.split("_"))


def array(name: str, values: list[float]) -> str:
    body = ", ".join(literal(v) for v in values)
    return f"static const double {name}[{len(values)}] = {{{body}}};"


class Arm:
    def __init__(self, ir_path: Path) -> None:
        ir: dict[str, Any] = json.loads(ir_path.read_text(encoding="utf-8"))
        self.name: str = ir["arm"]["name"]
        self.n: int = ir["arm"]["n"]
        self.functions: list[dict[str, Any]] = [
            {k: f[k] for k in ("name", "inputs", "outputs")} for f in ir["functions"]
        ]
        ref_path = ir_path.with_name(f"{self.name}.reference.json")
        self.reference: dict[str, Any] = json.loads(ref_path.read_text(encoding="utf-8"))

    def laws(self) -> list[str]:
        return [
            f["name"]
            for f in self.functions
            if [p["name"] for p in f["inputs"]][: len(SIGNALS)] == SIGNALS and len(f["outputs"]) == 1
        ]


def data_and_callers(arm: Arm, cpp: bool) -> tuple[list[str], list[str]]:
    """The arrays and callers of one arm, and its entries of the case table."""
    lines: list[str] = []
    entries: list[str] = []
    samples = arm.reference["samples"]
    # Functions of one output; the closed-loop functions (three, for the simulator) are checked
    # against the functions they fuse in tests/closed_loop.rs.
    for f in (f for f in arm.functions if len(f["outputs"]) == 1):
        ev = arm.reference["functions"][f["name"]]
        tag = f"{arm.name}_{f['name']}"
        lens = []
        for k, p in enumerate(f["inputs"]):
            flat = [x for s in ev["inputs"][p["name"]] for x in row_major(s, p["shape"])]
            assert len(flat) == samples * p["shape"][0] * p["shape"][1], (tag, p["name"])
            lines.append(array(f"{tag}_in{k}", flat))
            lens.append(p["shape"][0] * p["shape"][1])
        (out,) = f["outputs"]
        want = [x for s in ev["outputs"][out["name"]] for x in row_major(s, out["shape"])]
        lines.append(array(f"{tag}_out", want))
        ins = ", ".join(f"{tag}_in{k}" for k in range(len(f["inputs"])))
        lines.append(f"static const double *const {tag}_ins[] = {{{ins}}};")
        lines.append(f"static const size_t {tag}_lens[] = {{{', '.join(map(str, lens))}}};")
        lines.append(f"static int call_{tag}(const double *const *in, double *out) {{")
        if not cpp:
            args = [f"in[{k}][0]" if p["shape"] == [1, 1] else f"in[{k}]" for k, p in enumerate(f["inputs"])]
            lines.append(f"    return hinfgen_{tag}({', '.join(args + ['out'])});")
        else:
            cls = f"hinfgen::{camel(arm.name)}"
            args = []
            for k, p in enumerate(f["inputs"]):
                size = p["shape"][0] * p["shape"][1]
                if p["shape"] == [1, 1]:
                    args.append(f"in[{k}][0]")
                    continue
                lines.append(f"    std::array<double, {size}> a{k};")
                lines.append(f"    std::memcpy(a{k}.data(), in[{k}], sizeof a{k});")
                args.append(f"a{k}")
            lines.append(f"    const auto y = {cls}::{f['name']}({', '.join(args)});")
            if out["shape"] == [1, 1]:
                lines.append("    out[0] = y;")
            else:
                lines.append("    std::memcpy(out, y.data(), sizeof y);")
            lines.append("    return 0;")
        lines.append("}")
        entries.append(
            f'    {{"{arm.name}", "{f["name"]}", {len(f["inputs"])}, {tag}_lens, {tag}_ins, '
            f"{out['shape'][0] * out['shape'][1]}, {tag}_out, {samples}, call_{tag}}},"
        )
    return lines, entries


def controller_checks_c(arm: Arm) -> list[str]:
    """Per arm: the controller's layout, defaults, laws, saturation and status codes, in C."""
    a, n, laws = arm.name, arm.n, arm.laws()
    law_calls = "\n".join(
        f"""    c.law = HINFGEN_LAW_{law.upper()};
    CHECK(hinfgen_{a}_controller_update(&c, q, qd, q_ref, qd_ref, qdd_ref, tau) == HINFGEN_OK);
    CHECK(hinfgen_{a}_{law}(q, qd, q_ref, qd_ref, qdd_ref, c.kp, c.kv, c.p21, c.p22, c.r, want) == HINFGEN_OK);
    for (int i = 0; i < {n}; i++) {{
        const double e = c.effort[i];
        CHECK(tau[i] == (want[i] > e ? e : (want[i] < -e ? -e : want[i])));
    }}"""
        for law in laws
    )
    return f"""
static int controller_{a}(void) {{
    int failures = 0;
    hinfgen_{a}_controller c;
    double q[{n}], qd[{n}], q_ref[{n}], qd_ref[{n}], qdd_ref[{n}], tau[{n}], want[{n}];
    for (int i = 0; i < {n}; i++) {{
        q[i] = 0.1 * (i + 1); qd[i] = -0.2 + 0.05 * i; q_ref[i] = q[i] + 0.3; qd_ref[i] = 0.4; qdd_ref[i] = -0.5;
    }}
    CHECK(hinfgen_{a}_controller_size() == sizeof c);
    CHECK(hinfgen_{a}_controller_init(&c) == HINFGEN_OK);
    CHECK(c.law == HINFGEN_LAW_HINF_TORQUE);
    for (int i = 0; i < {n}; i++) CHECK(c.effort[i] == hinfgen_{a}_effort[i]);
{law_calls}
    /* saturation: each joint's torque clipped to +-effort, with limits below and above it */
    CHECK(hinfgen_{a}_hinf_torque(q, qd, q_ref, qd_ref, qdd_ref, c.kp, c.kv, c.p21, c.p22, c.r, want) == HINFGEN_OK);
    for (int i = 0; i < {n}; i++) c.effort[i] = (i % 2 == 0) ? 0.5 * fabs(want[i]) : 2.0 * fabs(want[i]) + 1.0;
    CHECK(hinfgen_{a}_controller_update(&c, q, qd, q_ref, qd_ref, qdd_ref, tau) == HINFGEN_OK);
    for (int i = 0; i < {n}; i++) {{
        const double e = c.effort[i];
        CHECK(tau[i] == (want[i] > e ? e : (want[i] < -e ? -e : want[i])));
        if (i % 2 == 0 && want[i] != 0.0) CHECK(fabs(tau[i]) == e);
    }}
    for (int i = 0; i < {n}; i++) tau[i] = 42.0;
    c.effort[0] = 0.0;
    CHECK(hinfgen_{a}_controller_update(&c, q, qd, q_ref, qd_ref, qdd_ref, tau) == HINFGEN_ERR_EFFORT);
    c.effort[0] = NAN;
    CHECK(hinfgen_{a}_controller_update(&c, q, qd, q_ref, qd_ref, qdd_ref, tau) == HINFGEN_ERR_EFFORT);
    CHECK(hinfgen_{a}_controller_init(&c) == HINFGEN_OK);
    c.law = 99;
    CHECK(hinfgen_{a}_controller_update(&c, q, qd, q_ref, qd_ref, qdd_ref, tau) == HINFGEN_ERR_LAW);
    c.law = HINFGEN_LAW_HINF_TORQUE;
    CHECK(hinfgen_{a}_controller_update(NULL, q, qd, q_ref, qd_ref, qdd_ref, tau) == HINFGEN_ERR_NULL);
    CHECK(hinfgen_{a}_controller_update(&c, q, qd, q_ref, NULL, qdd_ref, tau) == HINFGEN_ERR_NULL);
    CHECK(hinfgen_{a}_controller_update(&c, q, qd, q_ref, qd_ref, qdd_ref, NULL) == HINFGEN_ERR_NULL);
    CHECK(hinfgen_{a}_gravity(NULL, tau) == HINFGEN_ERR_NULL);
    CHECK(hinfgen_{a}_controller_init(NULL) == HINFGEN_ERR_NULL);
    {{
        /* pointers one byte past an aligned buffer one element longer than the port */
        double buf[{n} + 1];
        for (int i = 0; i < {n} + 1; i++) buf[i] = 0.0;
        double *odd = (double *)(void *)((char *)buf + 1);
        CHECK(hinfgen_{a}_gravity(q, odd) == HINFGEN_ERR_ALIGN);
        CHECK(hinfgen_{a}_gravity(odd, tau) == HINFGEN_ERR_ALIGN);
    }}
    for (int i = 0; i < {n}; i++) CHECK(tau[i] == 42.0);
    /* an output may alias an input */
    CHECK(hinfgen_{a}_gravity(q, want) == HINFGEN_OK);
    CHECK(hinfgen_{a}_gravity(q, q) == HINFGEN_OK);
    for (int i = 0; i < {n}; i++) CHECK(q[i] == want[i]);
    if (failures) fprintf(stderr, "controller_{a}: %d failed checks\\n", failures);
    return failures;
}}""".splitlines()


def controller_checks_cpp(arm: Arm) -> list[str]:
    """Per arm, through the C++ wrapper: the controller against the law it runs."""
    a, cls = arm.name, f"hinfgen::{camel(arm.name)}"
    return f"""
static int controller_{a}() {{
    int failures = 0;
    {cls}::Controller c;
    {cls}::Vector q{{}}, qd{{}}, q_ref{{}}, qd_ref{{}}, qdd_ref{{}}, tau{{}};
    for (std::size_t i = 0; i < {cls}::n; i++) {{
        q[i] = 0.1 * double(i + 1); qd[i] = 0.2; q_ref[i] = q[i] - 0.3; qd_ref[i] = -0.4; qdd_ref[i] = 0.5;
    }}
    CHECK(c.law() == hinfgen::Law::hinf_torque);
    CHECK(c.update(q, qd, q_ref, qd_ref, qdd_ref, tau) == hinfgen::Status::ok);
    const auto& r = c.raw();
    {cls}::Matrix kp{{}}, kv{{}}, p21{{}}, p22{{}};
    std::memcpy(kp.data(), r.kp, sizeof kp);
    std::memcpy(kv.data(), r.kv, sizeof kv);
    std::memcpy(p21.data(), r.p21, sizeof p21);
    std::memcpy(p22.data(), r.p22, sizeof p22);
    auto want = {cls}::hinf_torque(q, qd, q_ref, qd_ref, qdd_ref, kp, kv, p21, p22, r.r);
    for (std::size_t i = 0; i < {cls}::n; i++) {{
        const double e = {cls}::effort()[i];
        const double w = want[i] > e ? e : (want[i] < -e ? -e : want[i]);
        CHECK(tau[i] == w);
    }}
    c.set_law(hinfgen::Law::computed_torque);
    CHECK(c.update(q, qd, q_ref, qd_ref, qdd_ref, tau) == hinfgen::Status::ok);
    want = {cls}::computed_torque(q, qd, q_ref, qd_ref, qdd_ref, kp, kv, p21, p22, r.r);
    for (std::size_t i = 0; i < {cls}::n; i++) {{
        const double e = {cls}::effort()[i];
        const double w = want[i] > e ? e : (want[i] < -e ? -e : want[i]);
        CHECK(tau[i] == w);
    }}
    c.raw().law = 7;
    CHECK(c.update(q, qd, q_ref, qd_ref, qdd_ref, tau) == hinfgen::Status::err_law);
    if (failures) std::fprintf(stderr, "controller_{a}: %d failed checks\\n", failures);
    return failures;
}}""".splitlines()


def render(arms: list[Arm], cpp: bool) -> str:
    head = (
        ["#include <array>", "#include <cmath>", "#include <cstdio>", "#include <cstring>", '#include "hinfgen.hpp"']
        if cpp
        else ["#include <math.h>", "#include <stdio.h>", '#include "hinfgen.h"']
    )
    lines = ["/* Written by tools/ffi_tests.py from design/ir: do not edit. */", *head, '#include "reference_check.h"']
    table: list[str] = []
    for arm in arms:
        data, entries = data_and_callers(arm, cpp)
        lines += data
        table += entries
        lines += controller_checks_cpp(arm) if cpp else controller_checks_c(arm)
    lines.append("static const struct reference_case CASES[] = {")
    lines += table
    lines.append("};")
    lines.append("int main(void) {" if not cpp else "int main() {")
    lines.append(f'    int failures = check_cases(CASES, sizeof CASES / sizeof CASES[0], "{"C++" if cpp else "C"}");')
    for arm in arms:
        lines.append(f"    failures += controller_{arm.name}();")
    lines.append("    return failures == 0 ? 0 : 1;")
    lines.append("}")
    return "\n".join(lines) + "\n"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ir", type=Path, default=ROOT / "design" / "ir")
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args()
    paths = sorted(p for p in args.ir.glob("*.json") if not p.name.endswith(".reference.json"))
    arms = [Arm(p) for p in paths]
    args.out.mkdir(parents=True, exist_ok=True)
    for name, cpp in (("reference_c.c", False), ("reference_cpp.cpp", True)):
        text = render(arms, cpp)
        target = args.out / name
        if not target.exists() or target.read_text(encoding="utf-8") != text:
            target.write_text(text, encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
