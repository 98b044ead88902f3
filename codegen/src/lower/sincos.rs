//! Sine–cosine pairing. Input: a function's IR instructions. Output: [`Op`]s in which every
//! `sin`/`cos` pair of one angle is one [`Op::SinCos`] ([`fuse_sincos`]), and pairs of those are
//! one [`Op::SinCos2`] where their angles can be computed first ([`batch_sincos`]).

use std::collections::{BTreeMap, BTreeSet};

use super::op::{Op, defines, reads};
use crate::ir::{Instr, UnaryOp};

/// Fuse every pair of `sin(x)` and `cos(x)` of the same temporary into one `sincos(x)` at the
/// place of the first: both depend only on x, which is defined before either, so moving the
/// second up is legal, and the pair shares one argument reduction.
pub fn fuse_sincos(instructions: &[Instr]) -> Vec<Op> {
    let mut sin_of: BTreeMap<usize, usize> = BTreeMap::new();
    let mut cos_of: BTreeMap<usize, usize> = BTreeMap::new();
    for instr in instructions {
        match *instr {
            Instr::Unary { op: UnaryOp::Sin, arg, out } => {
                sin_of.entry(arg).or_insert(out);
            }
            Instr::Unary { op: UnaryOp::Cos, arg, out } => {
                cos_of.entry(arg).or_insert(out);
            }
            _ => {}
        }
    }
    let mut out = Vec::with_capacity(instructions.len());
    let mut done: BTreeSet<usize> = BTreeSet::new(); // arguments already fused
    for instr in instructions {
        match *instr {
            Instr::Unary { op: UnaryOp::Sin | UnaryOp::Cos, arg, out: o }
                if sin_of.get(&arg).is_some_and(|s| cos_of.contains_key(&arg) && (*s == o || cos_of[&arg] == o)) =>
            {
                if done.insert(arg) {
                    out.push(Op::SinCos { arg, sin_out: sin_of[&arg], cos_out: cos_of[&arg] });
                }
            }
            _ => out.push(Op::Ir(instr.clone())),
        }
    }
    out
}

/// Pair the `sincos` of two angles into one `math::sincos2`, where the angles can all
/// be known first: an angle whose computation (its whole dependency cone) holds no other sine or
/// cosine. Those cones move to the front of the function, in their order, and the batches right
/// after them; moving pure operations up past code that does not read them changes no value.
/// With FMA a pair is one pass of 128-bit instructions instead of two; without it, `sincos2` is
/// two calls of `math::sincos`. An odd count's last angle stays a plain `math::sincos`.
pub fn batch_sincos(ops: Vec<Op>) -> Vec<Op> {
    let mut definer: BTreeMap<usize, usize> = BTreeMap::new();
    for (k, op) in ops.iter().enumerate() {
        for t in defines(op) {
            definer.insert(t, k);
        }
    }
    // The cone of each sincos argument; None if it holds a transcendental (another sincos).
    let cone = |arg: usize| -> Option<BTreeSet<usize>> {
        let mut seen = BTreeSet::new();
        let mut todo = vec![arg];
        while let Some(t) = todo.pop() {
            let Some(&k) = definer.get(&t) else { continue };
            if !seen.insert(k) {
                continue;
            }
            match &ops[k] {
                Op::Ir(Instr::Unary { op: UnaryOp::Sin | UnaryOp::Cos, .. }) | Op::SinCos { .. } => return None,
                op => todo.extend(reads(op)),
            }
        }
        Some(seen)
    };
    let mut front: BTreeSet<usize> = BTreeSet::new();
    let mut batched: Vec<(usize, [usize; 3])> = Vec::new(); // position, (arg, sin_out, cos_out)
    for (k, op) in ops.iter().enumerate() {
        if let Op::SinCos { arg, sin_out, cos_out } = *op
            && let Some(c) = cone(arg)
        {
            front.extend(c);
            batched.push((k, [arg, sin_out, cos_out]));
        }
    }
    if batched.len() < 2 {
        return ops;
    }
    let moved: BTreeSet<usize> = front.iter().copied().chain(batched.iter().map(|(k, _)| *k)).collect();
    let mut slots: Vec<Option<Op>> = ops.into_iter().map(Some).collect();
    let mut out: Vec<Op> = front.iter().filter_map(|&k| slots[k].take()).collect();
    for pair in batched.chunks(2) {
        match *pair {
            [(_, a), (_, b)] => {
                out.push(Op::SinCos2 { args: [a[0], b[0]], sin_out: [a[1], b[1]], cos_out: [a[2], b[2]] });
            }
            [(_, [arg, sin_out, cos_out])] => out.push(Op::SinCos { arg, sin_out, cos_out }),
            _ => unreachable!("chunks of two"),
        }
    }
    out.extend((0..slots.len()).filter(|k| !moved.contains(k)).filter_map(|k| slots[k].take()));
    out
}
