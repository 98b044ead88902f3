//! Multiply–add fusion. Input: [`Op`]s in SSA order. Output: the same, with each product read
//! only by one sum folded into it as an [`Op::MulAdd`] ([`fuse_mul_add`]).

use std::collections::{BTreeMap, BTreeSet};

use super::op::{Op, reads};
use crate::ir::{BinaryOp, Instr, UnaryOp};

/// Fuse each product (`mul`, `sq`) whose value is read exactly once, by an `add` or `sub`, into
/// that sum as one `mul_add` at the sum's place. The IR is in SSA form, so the product's operands
/// still hold their values there; the product itself disappears. Where both terms of a sum are
/// such products, the one defined later is fused: the other is likelier to be ready already.
/// Without the `fma` target feature `mul_add` is the same product and sum, so this changes no
/// result of a generic build.
pub fn fuse_mul_add(ops: Vec<Op>) -> Vec<Op> {
    let mut reads_of: BTreeMap<usize, usize> = BTreeMap::new();
    for op in &ops {
        for t in reads(op) {
            *reads_of.entry(t).or_insert(0) += 1;
        }
    }
    // Products read once: their temporary -> (position, a, b).
    let mut products: BTreeMap<usize, (usize, usize, usize)> = BTreeMap::new();
    for (k, op) in ops.iter().enumerate() {
        let (a, b, out) = match *op {
            Op::Ir(Instr::Binary { op: BinaryOp::Mul, lhs, rhs, out }) => (lhs, rhs, out),
            Op::Ir(Instr::Unary { op: UnaryOp::Sq, arg, out }) => (arg, arg, out),
            _ => continue,
        };
        if reads_of.get(&out) == Some(&1) {
            products.insert(out, (k, a, b));
        }
    }
    let mut fused_away: BTreeSet<usize> = BTreeSet::new(); // positions of the products fused
    let mut replaced: BTreeMap<usize, Op> = BTreeMap::new(); // position of a sum -> its fused form
    for (k, op) in ops.iter().enumerate() {
        let Op::Ir(Instr::Binary { op: sum @ (BinaryOp::Add | BinaryOp::Sub), lhs, rhs, out }) = *op else {
            continue;
        };
        // a product is read once, so no other sum can have taken it
        let pick = |t: usize| products.get(&t).copied();
        let choice = match (pick(lhs), pick(rhs)) {
            (Some(l), Some(r)) if r.0 > l.0 => Some((r, lhs, true)),
            (Some(l), _) => Some((l, rhs, false)),
            (None, Some(r)) => Some((r, lhs, true)),
            (None, None) => None,
        };
        let Some(((at, a, b), c, product_is_rhs)) = choice else {
            continue;
        };
        let subtract = sum == BinaryOp::Sub;
        fused_away.insert(at);
        replaced.insert(
            k,
            Op::MulAdd {
                a,
                b,
                c,
                negate_product: subtract && product_is_rhs,
                negate_addend: subtract && !product_is_rhs,
                out,
            },
        );
    }
    ops.into_iter()
        .enumerate()
        .filter(|(k, _)| !fused_away.contains(k))
        .map(|(k, op)| replaced.remove(&k).unwrap_or(op))
        .collect()
}
