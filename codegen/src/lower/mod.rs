//! Lowering: the passes between a validated IR function and the statements printed for it.
//!
//! Input: a function's SSA instructions ([`Instr`], each temporary defined once, in an order in
//! which every read follows its definition). Output: the same computation as a list of [`Op`]s,
//! in that order too, and a work-array slot for each temporary. The passes run in this order,
//! one file each:
//!
//! 1. [`sincos`]: `sin(x)` and `cos(x)` of one temporary become one `sincos(x)`, and pairs of
//!    those whose angles can be computed first become one two-lane `sincos2`;
//! 2. [`fma`]: a product read only by one sum becomes one `mul_add`;
//! 3. [`slots`]: temporaries get the slots of a small work array (register allocation).
//!
//! No pass changes a value of a build without the `fma` target feature; printing the result
//! is [`crate::view`]'s job.

use crate::ir::Instr;

pub mod fma;
pub mod sincos;
pub mod slots;

pub use fma::fuse_mul_add;
pub use sincos::{batch_sincos, fuse_sincos};
pub use slots::allocate_slots;

/// An instruction as printed: the IR's, plus the fused forms the passes create.
#[derive(Debug, Clone, PartialEq)]
pub enum Op {
    Ir(Instr),
    /// `(sin_out, cos_out) = math::sincos(arg)`: one evaluation where the IR asks for both.
    SinCos {
        arg: usize,
        sin_out: usize,
        cos_out: usize,
    },
    /// `(sin_out, cos_out) = math::sincos2(args)`: two angles at once.
    SinCos2 {
        args: [usize; 2],
        sin_out: [usize; 2],
        cos_out: [usize; 2],
    },
    /// `out = math::mul_add(±a, b, ±c)`: a product read only by one sum or difference, fused
    /// into it. `negate_product` makes it c − a b, `negate_addend` a b − c.
    MulAdd {
        a: usize,
        b: usize,
        c: usize,
        negate_product: bool,
        negate_addend: bool,
        out: usize,
    },
}

/// Passes 1 and 2 over one function's instructions, in order.
pub fn lower(instructions: &[Instr]) -> Vec<Op> {
    fuse_mul_add(batch_sincos(fuse_sincos(instructions)))
}

/// The temporaries `op` reads.
pub fn reads(op: &Op) -> Vec<usize> {
    match op {
        Op::SinCos { arg, .. } => vec![*arg],
        Op::MulAdd { a, b, c, .. } => vec![*a, *b, *c],
        Op::SinCos2 { args, .. } => args.to_vec(),
        Op::Ir(instr) => match *instr {
            Instr::Input { .. } | Instr::Const { .. } => vec![],
            Instr::Output { arg, .. } | Instr::Unary { arg, .. } => vec![arg],
            Instr::Binary { lhs, rhs, .. } => vec![lhs, rhs],
        },
    }
}

/// The temporaries `op` defines.
pub fn defines(op: &Op) -> Vec<usize> {
    match op {
        Op::SinCos { sin_out, cos_out, .. } => vec![*sin_out, *cos_out],
        Op::MulAdd { out, .. } => vec![*out],
        Op::SinCos2 { sin_out, cos_out, .. } => sin_out.iter().chain(cos_out).copied().collect(),
        Op::Ir(instr) => match *instr {
            Instr::Input { out, .. }
            | Instr::Const { out, .. }
            | Instr::Unary { out, .. }
            | Instr::Binary { out, .. } => {
                vec![out]
            }
            Instr::Output { .. } => vec![],
        },
    }
}
