//! Output placement. Input: [`Op`]s in SSA order. Output: the same, with each write of an output
//! element right after the op that computes its value ([`store_early`]).

use std::collections::BTreeMap;

use super::op::{Op, defines};
use crate::ir::Instr;

/// Move each output write up to just after the op that defines the value it writes. CasADi
/// writes many outputs at the end of a function (a mass matrix's entries, after the whole
/// recursion); there every value written must stay live until then, and LLVM spills most of them
/// to the stack and reloads them for the write. Written as soon as it is known, a value that
/// nothing else reads dies at once. Each output element is written exactly once and outputs are
/// never read, so the move changes no value.
pub fn store_early(ops: Vec<Op>) -> Vec<Op> {
    let mut after: BTreeMap<usize, Vec<Op>> = BTreeMap::new(); // temporary -> writes of it
    let mut rest = Vec::with_capacity(ops.len());
    for op in ops {
        match op {
            Op::Ir(Instr::Output { arg, .. }) => after.entry(arg).or_default().push(op),
            op => rest.push(op),
        }
    }
    let mut out = Vec::with_capacity(rest.len() + after.len());
    for op in rest {
        let defined = defines(&op);
        out.push(op);
        for t in defined {
            out.extend(after.remove(&t).unwrap_or_default());
        }
    }
    out
}
