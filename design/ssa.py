"""CasADi SX functions as the IR's instruction lists: SSA over temporaries 0, 1, 2, ..., with
stable op names, and the operation count every derivation is compared by.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable
from typing import Any

import casadi as ca
import numpy as np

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
    ca.OP_LE: "le",  # 1 or 0: CasADi's derivative of fmin and fmax
}


class IRError(ValueError):
    pass


def finite(x: Any) -> float:
    v = float(x)
    if not np.isfinite(v):
        raise IRError(f"non-finite constant {v} in the graph")
    return v + 0.0  # normalise -0.0 to 0.0 so the bytes do not depend on how a zero arose


def instructions(f: ca.Function, constant: Callable[[Any], float] = finite) -> list[dict[str, Any]]:
    """The SX function's algorithm as SSA instructions over temporaries 0, 1, 2, ...; each
    constant through `constant` (by default refused unless finite)."""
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
            out.append({"op": "const", "value": constant(f.instruction_constant(k)), "out": define(outs[0])})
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
    return shared_reciprocals(out)


def shared_reciprocals(instrs: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """The instructions with every divisor of two or more divisions inverted once and those
    divisions made products by its reciprocal, renumbered in order.

    CasADi folds x · (1/d) back into x / d, so a graph that multiplies by a reciprocal it formed
    once (the LDLᵀ solves' 1/D_j) holds one division per use. A division has about four times the
    latency of a product and does not pipeline: the Panda's forward-dynamics derivatives held 145
    of them. An `inv` of the divisor that the graph already has is reused; x · (1/d) may differ
    from x / d in the last bit.
    """
    uses = Counter(i["args"][1] for i in instrs if i["op"] == "div")
    shared = {d for d, c in uses.items() if c >= 2}
    if not shared:
        return instrs
    out: list[dict[str, Any]] = []
    rename: dict[int, int] = {}
    reciprocal: dict[int, int] = {}  # divisor (old temporary) -> its reciprocal (new temporary)
    next_tmp = 0

    def emit(instr: dict[str, Any], old: int | None) -> int:
        nonlocal next_tmp
        instr["out"] = next_tmp
        next_tmp += 1
        out.append(instr)
        if old is not None:
            rename[old] = instr["out"]
        return int(instr["out"])

    for i in instrs:
        op = i["op"]
        if op == "output":
            out.append({**i, "arg": rename[i["arg"]]})
        elif op == "inv" and i["args"][0] in shared:
            d = i["args"][0]
            if d in reciprocal:
                rename[i["out"]] = reciprocal[d]
            else:
                reciprocal[d] = emit({"op": "inv", "args": [rename[d]]}, i["out"])
        elif op == "div" and i["args"][1] in shared:
            a, d = i["args"]
            if d not in reciprocal:
                reciprocal[d] = emit({"op": "inv", "args": [rename[d]]}, None)
            emit({"op": "mul", "args": [rename[a], reciprocal[d]]}, i["out"])
        elif "args" in i:
            emit({**i, "args": [rename[a] for a in i["args"]]}, i["out"])
        else:
            emit(dict(i), i["out"])
    return out


def op_counts(instrs: list[dict[str, Any]]) -> dict[str, int]:
    """Arithmetic operations by name (inputs, outputs, constants and copies are not counted)."""
    c = Counter(i["op"] for i in instrs if i["op"] not in ("input", "output", "const", "copy"))
    return dict(sorted(c.items()))


def op_count(f: ca.Function) -> int:
    """Arithmetic operations of an SX function as the IR holds it (what its op_count counts); any
    constant, a non-finite one too (an arm that makes one is refused with its reason elsewhere)."""
    return sum(op_counts(instructions(f, float)).values())


def ops_after_cse(inputs: list[ca.SX], outputs: list[ca.SX]) -> int:
    """`op_count` of the function of `inputs` to `outputs` after CasADi's CSE, as
    design/functions.py builds every generated function."""
    return op_count(ca.Function("ops", inputs, ca.cse([ca.densify(e) for e in outputs])))
