//! Printing one function: its signature, its work array and output buffers, and one statement
//! per lowered op ([`crate::lower`]), with the doc comment that gives its arguments, shapes, units
//! and op counts.

use super::structs::{FnView, ParamView, StmtView};
use super::types::{Scalar, port_argument, port_value};
use crate::ir::{BinaryOp, Function, Instr, Port, UnaryOp};
use crate::lower::{self, Op};

fn shape_text(port: &Port) -> String {
    match port.shape {
        [1, 1] => "scalar".to_owned(),
        [r, 1] => format!("{r}-vector"),
        [r, c] => format!("{r}x{c} matrix, row-major"),
    }
}

/// How element `nz` (column-major) of a port is addressed.
fn element_access(port: &Port, nz: usize) -> String {
    let r = port.shape[0];
    match port.shape {
        [1, 1] => port.name.clone(),
        [_, 1] => format!("{}[{nz}]", port.name),
        _ => format!("{}[{}][{}]", port.name, nz % r, nz / r),
    }
}

/// The buffers a function's outputs are written into. One output is its own local, returned
/// as it is. Several are the fields of one tuple, `_out`, which is returned whole, so that rustc
/// builds it in the caller's return slot: each element is stored there as it is computed, rather
/// than kept (in registers or on the stack) until a tuple of separate buffers is assembled at the
/// end. The leading underscore keeps `_out` outside the IR's name space, as `WORK`.
#[derive(Clone, Copy)]
enum Outputs {
    One,
    Tuple,
}

const OUT: &str = "_out";

impl Outputs {
    fn of(f: &Function) -> Self {
        if f.outputs.len() == 1 { Outputs::One } else { Outputs::Tuple }
    }

    /// How element `nz` of output `k` is written.
    fn access(self, port: &Port, k: usize, nz: usize) -> String {
        match (self, port.shape) {
            (Outputs::One, [1, 1]) => format!("{}[0]", port.name),
            (Outputs::One, _) => element_access(port, nz),
            (Outputs::Tuple, [1, 1]) => format!("{OUT}.{k}"),
            (Outputs::Tuple, [_, 1]) => format!("{OUT}.{k}[{nz}]"),
            (Outputs::Tuple, [r, _]) => format!("{OUT}.{k}[{}][{}]", nz % r, nz / r),
        }
    }

    /// The declarations of the buffers.
    fn decls(self, ports: &[Port], scalar: Scalar) -> Vec<String> {
        match self {
            Outputs::One => ports
                .iter()
                .map(|p| match p.shape {
                    // a scalar uses a one-element array
                    [1, 1] => format!("let mut {} = [{}; 1];", p.name, scalar.unwritten()),
                    _ => format!("let mut {} = {};", p.name, unwritten_buffer(p, scalar)),
                })
                .collect(),
            Outputs::Tuple => {
                let fields: Vec<String> = ports.iter().map(|p| unwritten_buffer(p, scalar)).collect();
                vec![format!("let mut {OUT} = ({});", fields.join(", "))]
            }
        }
    }

    /// The return type.
    fn ty(self, ports: &[Port], scalar: Scalar) -> String {
        match (self, ports) {
            (Outputs::One, [p]) => port_value(p, scalar),
            _ => format!("({})", ports.iter().map(|p| port_value(p, scalar)).collect::<Vec<_>>().join(", ")),
        }
    }

    /// The expression returned.
    fn value(self, ports: &[Port]) -> String {
        match (self, ports) {
            (Outputs::One, [p]) if p.shape == [1, 1] => format!("{}[0]", p.name),
            (Outputs::One, [p]) => p.name.clone(),
            _ => OUT.to_owned(),
        }
    }
}

/// Name of the work array that holds the temporaries. The leading underscore puts it outside
/// the IR's name space `[a-z][a-z0-9_]*`, so no port can collide with it.
const WORK: &str = "_w";

/// The Rust expression of one operation. The generated crate's `math` module supplies sin and
/// cos and `libm` the other functions, so the crate is `no_std`; min and max are core's (an arm's
/// crate that saturates a torque needs no libm).
pub fn unary_expr(op: UnaryOp, a: &str, scalar: Scalar) -> String {
    let libm = |name: &str| scalar.libm(name);
    match op {
        UnaryOp::Neg => format!("-{a}"),
        UnaryOp::Sq => format!("{a} * {a}"),
        UnaryOp::Twice => format!("{a} + {a}"),
        UnaryOp::Inv => format!("{} / {a}", scalar.literal(1.0)),
        UnaryOp::Copy => a.to_owned(),
        UnaryOp::Abs if scalar == Scalar::F64x2 => format!("{a}.map(libm::fabs)"),
        UnaryOp::Abs => format!("libm::{}({a})", libm("fabs")),
        UnaryOp::Sin | UnaryOp::Cos => format!("math::{}({a})", op.name()),
        UnaryOp::Sqrt
        | UnaryOp::Tan
        | UnaryOp::Asin
        | UnaryOp::Acos
        | UnaryOp::Atan
        | UnaryOp::Exp
        | UnaryOp::Log
        | UnaryOp::Sinh
        | UnaryOp::Cosh
        | UnaryOp::Tanh
            if scalar == Scalar::F64x2 =>
        {
            format!("{a}.map(libm::{})", op.name())
        }
        UnaryOp::Sqrt
        | UnaryOp::Tan
        | UnaryOp::Asin
        | UnaryOp::Acos
        | UnaryOp::Atan
        | UnaryOp::Exp
        | UnaryOp::Log
        | UnaryOp::Sinh
        | UnaryOp::Cosh
        | UnaryOp::Tanh => format!("libm::{}({a})", libm(op.name())),
    }
}

/// See [`unary_expr`].
pub fn binary_expr(op: BinaryOp, a: &str, b: &str, scalar: Scalar) -> String {
    let libm = |name: &str| scalar.libm(name);
    match op {
        BinaryOp::Add => format!("{a} + {b}"),
        BinaryOp::Sub => format!("{a} - {b}"),
        BinaryOp::Mul => format!("{a} * {b}"),
        BinaryOp::Div => format!("{a} / {b}"),
        BinaryOp::Pow | BinaryOp::Atan2 if scalar == Scalar::F64x2 => {
            format!("{a}.zip({b}, libm::{})", if op == BinaryOp::Pow { "pow" } else { "atan2" })
        }
        BinaryOp::Pow => format!("libm::{}({a}, {b})", libm("pow")),
        BinaryOp::Atan2 => format!("libm::{}({a}, {b})", libm("atan2")),
        BinaryOp::Min => format!("{}::min({a}, {b})", scalar.name()),
        BinaryOp::Max => format!("{}::max({a}, {b})", scalar.name()),
        // 1 or 0, without a branch
        BinaryOp::Le if scalar == Scalar::F64x2 => format!("{a}.zip({b}, |x, y| f64::from(u8::from(x <= y)))"),
        BinaryOp::Le => format!("{}::from(u8::from({a} <= {b}))", scalar.name()),
    }
}

/// A port's value before its elements are written: `scalar.unwritten()` in its shape.
fn unwritten_buffer(port: &Port, scalar: Scalar) -> String {
    let z = scalar.unwritten();
    match port.shape {
        [1, 1] => z,
        [r, 1] => format!("[{z}; {r}]"),
        [r, c] => format!("[[{z}; {c}]; {r}]"),
    }
}

/// The view of one validated function, printed in `scalar`.
pub fn function_view(f: &Function, scalar: Scalar) -> FnView {
    let ops = lower::lower(&f.instructions);
    let fused = ops
        .iter()
        .map(|o| match o {
            Op::SinCos { .. } => 1,
            Op::SinCos2 { .. } => 2,
            _ => 0,
        })
        .sum::<usize>();
    let batches = ops.iter().filter(|o| matches!(o, Op::SinCos2 { .. })).count();
    let multiply_adds = ops.iter().filter(|o| matches!(o, Op::MulAdd { .. })).count();
    let (slot_of, work_len) = lower::allocate_slots(&ops);
    let w = |t: usize| format!("{WORK}[{}]", slot_of[&t]);
    let mut decls = Vec::new();
    if work_len > 0 {
        decls.push(format!("let mut {WORK} = [{}; {work_len}];", scalar.zero()));
    }
    let outputs = Outputs::of(f);
    decls.extend(outputs.decls(&f.outputs, scalar));
    let mut stmts = Vec::with_capacity(f.instructions.len());
    let mut read = vec![false; f.inputs.len()];
    for op in &ops {
        let instr = match op {
            Op::SinCos { arg, sin_out, cos_out } => {
                let lhs = format!("({}, {})", w(*sin_out), w(*cos_out));
                stmts.push(StmtView { lhs, expr: format!("math::sincos({})", w(*arg)) });
                continue;
            }
            Op::SinCos2 { args, sin_out, cos_out } => {
                let lanes = |[a, b]: [usize; 2]| format!("[{}, {}]", w(a), w(b));
                let lhs = format!("({}, {})", lanes(*sin_out), lanes(*cos_out));
                stmts.push(StmtView { lhs, expr: format!("math::sincos2({})", lanes(*args)) });
                continue;
            }
            Op::MulAdd { a, b, c, negate_product, negate_addend, out } => {
                let sign = |negate: bool| if negate { "-" } else { "" };
                let expr = format!(
                    "math::mul_add({}{}, {}, {}{})",
                    sign(*negate_product),
                    w(*a),
                    w(*b),
                    sign(*negate_addend),
                    w(*c)
                );
                stmts.push(StmtView { lhs: w(*out), expr });
                continue;
            }
            Op::Ir(instr) => instr,
        };
        let (lhs, expr) = match *instr {
            Instr::Input { input, nz, out } => {
                read[input] = true;
                (w(out), element_access(&f.inputs[input], nz))
            }
            Instr::Const { value, out } => (w(out), scalar.literal(value)),
            Instr::Unary { op, arg, out } => {
                let e = unary_expr(op, &w(arg), scalar);
                (w(out), e)
            }
            Instr::Binary { op, lhs, rhs, out } => {
                let e = binary_expr(op, &w(lhs), &w(rhs), scalar);
                (w(out), e)
            }
            Instr::Output { output, nz, arg } => (outputs.access(&f.outputs[output], output, nz), w(arg)),
        };
        stmts.push(StmtView { lhs, expr });
    }
    let ret_ty = outputs.ty(&f.outputs, scalar);
    let ret = outputs.value(&f.outputs);

    let mut doc = vec![f.doc.clone(), String::new(), "# Arguments".to_owned(), String::new()];
    for p in &f.inputs {
        doc.push(format!("* `{}`: {} ({}, unit {})", p.name, p.doc, shape_text(p), p.unit));
    }
    doc.extend([String::new(), "# Returns".to_owned(), String::new()]);
    for p in &f.outputs {
        doc.push(format!("* `{}`: {} ({}, unit {})", p.name, p.doc, shape_text(p), p.unit));
    }
    let breakdown: Vec<String> = f.op_counts.iter().map(|(k, v)| format!("{k} {v}")).collect();
    doc.extend([String::new(), format!("Total ops: {} ({})", f.op_count(), breakdown.join(", "))]);
    if fused > 0 {
        doc.push(if batches > 0 {
            format!("Each sin/cos pair of one angle is one `math::sincos` lane ({fused} here, in {batches} `sincos2` pairs).")
        } else {
            format!("Each sin/cos pair of one angle is one `math::sincos` ({fused} here).")
        });
    }
    if multiply_adds > 0 {
        doc.push(format!(
            "{multiply_adds} products are fused into the sums that read them (`math::mul_add`: one FMA \
             instruction where the build enables the `fma` target feature)."
        ));
    }

    FnView {
        doc,
        name: f.name.clone(),
        params: f.inputs.iter().map(|p| ParamView { name: p.name.clone(), ty: port_argument(p, scalar) }).collect(),
        ret_ty,
        unused: f.inputs.iter().zip(&read).filter(|(_, r)| !**r).map(|(p, _)| p.name.clone()).collect(),
        decls,
        stmts,
        ret,
    }
}
