//! The lowered instruction: an IR instruction or one of the fused forms the passes create, and the
//! temporaries each reads and defines.

use crate::ir::Instr;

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
