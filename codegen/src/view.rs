//! View structs: everything the templates print, already decided and formatted.
//!
//! Templates only loop and insert. Every choice (types, access paths, literal formatting,
//! which inputs are unused, doc text) is made here, once.

use std::collections::{BTreeMap, BTreeSet};

use crate::interface::{Arg, Interface, Kind, Method};
use crate::ir::{Angles, BinaryOp, Constants, Function, Instr, Ir, Model, Port, UnaryOp};

/// One generated module (one arm, or one fixture).
#[derive(Debug, Clone)]
pub struct ModuleView {
    pub banner: Vec<String>,
    pub doc: Vec<String>,
    pub constants: Vec<ConstView>,
    pub functions: Vec<FnView>,
    /// How the functions reach [`math`](crate::render::MATH_TEMPLATE): `use crate::math;` in a
    /// crate, or the whole module inline for a module that stands alone (a fixture).
    pub math: String,
    /// The arm's type and its `Arm` impl; absent for fixtures.
    pub arm: Option<ArmImplView>,
}

/// An arm's unit type, its `impl Arm<N>`, and its table of functions callable by name.
#[derive(Debug, Clone)]
pub struct ArmImplView {
    pub type_name: String,
    pub n: usize,
    /// The model's parameter struct.
    pub params_type: String,
    /// `NOMINAL`'s fields: (field, module constant).
    pub nominal: Vec<(String, String)>,
    pub methods: Vec<ImplMethodView>,
    pub flat: Vec<FlatView>,
}

/// A trait method's impl: forwards to the module function.
#[derive(Debug, Clone)]
pub struct ImplMethodView {
    pub name: String,
    pub params: Vec<ParamView>,
    pub ret_ty: String,
    /// The module function's arguments.
    pub call_args: Vec<String>,
}

/// A function in the by-name table: flat column-major slices in, one flat output.
#[derive(Debug, Clone)]
pub struct FlatView {
    pub name: String,
    pub inputs: Vec<String>,
    pub input_lens: Vec<usize>,
    pub output_len: usize,
    pub benchmark: bool,
    /// The typed call, with inputs loaded from `inputs[k]`.
    pub call: String,
    /// How the typed result `y` is stored into `out`.
    pub store: String,
}

/// The generic `Arm` trait and the parameter structs, once per crate.
#[derive(Debug, Clone)]
pub struct TraitView {
    /// One parameter struct per arm model in the crate.
    pub param_structs: Vec<ParamStructView>,
    pub methods: Vec<TraitMethodView>,
}

/// One model's parameter struct.
#[derive(Debug, Clone)]
pub struct ParamStructView {
    pub name: String,
    pub doc: String,
    pub fields: Vec<FieldView>,
}

/// A field of a parameter struct.
#[derive(Debug, Clone)]
pub struct FieldView {
    pub name: String,
    pub doc: String,
    pub ty: String,
    pub size: usize,
}

/// One trait method.
#[derive(Debug, Clone)]
pub struct TraitMethodView {
    pub doc: String,
    pub name: String,
    pub params: Vec<ParamView>,
    pub ret_ty: String,
}

/// A `pub const`.
#[derive(Debug, Clone)]
pub struct ConstView {
    pub doc: Vec<String>,
    pub name: String,
    pub ty: String,
    pub value: String,
}

/// One generated function.
#[derive(Debug, Clone)]
pub struct FnView {
    pub doc: Vec<String>,
    pub name: String,
    pub params: Vec<ParamView>,
    pub ret_ty: String,
    /// Inputs the function does not read; bound to `_` so the signature stays uniform.
    pub unused: Vec<String>,
    /// The work array and the output buffers.
    pub decls: Vec<String>,
    pub stmts: Vec<StmtView>,
    pub ret: String,
}

/// A function parameter.
#[derive(Debug, Clone)]
pub struct ParamView {
    pub name: String,
    pub ty: String,
}

/// `{lhs} = {expr};`
#[derive(Debug, Clone)]
pub struct StmtView {
    pub lhs: String,
    pub expr: String,
}

/// One arm as listed in lib.rs.
#[derive(Debug, Clone)]
pub struct ArmView {
    pub module: String,
    pub type_name: String,
    pub n: usize,
    /// `planar` or `spatial`.
    pub model: String,
    pub summary: String,
}

fn ret_type(outputs: &[Kind], n: &str) -> String {
    match outputs {
        [one] => one.value_type(n),
        many => format!("({})", many.iter().map(|k| k.value_type(n)).collect::<Vec<_>>().join(", ")),
    }
}

/// The arguments of a method; `params_ty` is the type of the parameter argument.
fn method_params(args: &[Arg], n: &str, params_ty: &str) -> Vec<ParamView> {
    args.iter()
        .map(|a| match a {
            Arg::Port { name, kind } => ParamView { name: name.clone(), ty: kind.param_type(n) },
            Arg::Params => ParamView { name: "p".to_owned(), ty: format!("&{params_ty}") },
        })
        .collect()
}

/// The trait of a crate whose arms all provide `methods`, and the parameter struct of each
/// model (`models`: one interface per model).
pub fn trait_view<'a>(methods: &[Method], models: impl Iterator<Item = &'a Interface>) -> TraitView {
    let param_structs = models
        .map(|i| ParamStructView {
            name: i.model.params_type().to_owned(),
            doc: match i.model {
                Model::Planar => "Physical parameters of a planar arm, per link.".to_owned(),
                Model::Spatial => {
                    "Inertial parameters of a URDF arm, per link (the body its joint moves), in the joint's frame."
                        .to_owned()
                }
            },
            fields: i
                .params
                .iter()
                .map(|p| FieldView {
                    name: p.name.clone(),
                    doc: if p.size == 1 {
                        format!("{} (one per link, unit {}).", upper_first(&p.doc), p.unit)
                    } else {
                        format!("{} ({} per link, unit {}).", upper_first(&p.doc), p.size, p.unit)
                    },
                    ty: if p.size == 1 { "[f64; N]".to_owned() } else { format!("[[f64; {}]; N]", p.size) },
                    size: p.size,
                })
                .collect(),
        })
        .collect();
    TraitView {
        param_structs,
        methods: methods
            .iter()
            .map(|m| TraitMethodView {
                doc: m.doc.clone(),
                name: m.name.clone(),
                params: method_params(&m.args, "N", "Self::Params"),
                ret_ty: ret_type(&m.outputs, "N"),
            })
            .collect(),
    }
}

fn upper_first(s: &str) -> String {
    let mut c = s.chars();
    c.next().map(|f| f.to_uppercase().collect::<String>() + c.as_str()).unwrap_or_default()
}

/// How a flat column-major slice is loaded as a typed argument, and how a typed result is stored.
fn load(kind: Kind, k: usize) -> String {
    match kind {
        Kind::Scalar => format!("inputs[{k}][0]"),
        Kind::Vector => format!("crate::flat::vector(inputs[{k}])"),
        Kind::Matrix | Kind::Rows(_) => format!("&crate::flat::matrix(inputs[{k}])"),
    }
}

fn store(kind: Kind) -> &'static str {
    match kind {
        Kind::Scalar => "out[0] = y;",
        Kind::Vector => "out.copy_from_slice(&y);",
        Kind::Matrix | Kind::Rows(_) => "crate::flat::store_matrix(&y, out);",
    }
}

fn arm_impl_view(ir: &Ir, interface: &Interface, type_name: &str) -> ArmImplView {
    let n = ir.arm.as_ref().map_or(0, |a| a.n);
    let nn = n.to_string();
    let params_type = interface.model.params_type();
    let mut methods = Vec::new();
    let mut flat = Vec::new();
    for (m, f) in interface.methods.iter().zip(&ir.functions) {
        let mut call_args = Vec::new();
        for a in &m.args {
            match a {
                Arg::Port { name, .. } => call_args.push(name.clone()),
                Arg::Params => call_args.extend(interface.params.iter().map(|p| format!("&p.{}", p.name))),
            }
        }
        methods.push(ImplMethodView {
            name: m.name.clone(),
            params: method_params(&m.args, &nn, &format!("crate::{params_type}<{nn}>")),
            ret_ty: ret_type(&m.outputs, &nn),
            call_args,
        });
        // Functions with one output are callable by name (all of an arm's, today).
        if let ([out], [port]) = (&m.outputs[..], &f.outputs[..]) {
            let kinds: Vec<Kind> = f.inputs.iter().filter_map(|p| Kind::of(p.shape, n)).collect();
            let args: Vec<String> = kinds.iter().enumerate().map(|(k, kind)| load(*kind, k)).collect();
            flat.push(FlatView {
                name: f.name.clone(),
                inputs: f.inputs.iter().map(|p| p.name.clone()).collect(),
                input_lens: f.inputs.iter().map(Port::numel).collect(),
                output_len: port.numel(),
                benchmark: f.benchmark,
                call: format!("{}({})", f.name, args.join(", ")),
                store: store(*out).to_owned(),
            });
        }
    }
    let nominal = interface.params.iter().map(|p| (p.name.clone(), p.name.to_uppercase())).collect();
    ArmImplView { type_name: type_name.to_owned(), n, params_type: params_type.to_owned(), nominal, methods, flat }
}

/// A Rust `f64` literal that parses back to exactly `x` (shortest round-trip form).
pub fn f64_literal(x: f64) -> String {
    // Debug prints the shortest digits that round-trip, always with a '.' or an exponent.
    format!("{x:?}_f64")
}

/// `paper_2link` -> `Paper2link`.
pub fn camel_case(snake: &str) -> String {
    snake
        .split('_')
        .filter(|s| !s.is_empty())
        .map(|s| {
            let mut c = s.chars();
            c.next().map(|first| first.to_ascii_uppercase().to_string() + c.as_str()).unwrap_or_default()
        })
        .collect()
}

fn value_type(port: &Port) -> String {
    match port.shape {
        [1, 1] => "f64".to_owned(),
        [r, 1] => format!("[f64; {r}]"),
        [r, c] => format!("[[f64; {c}]; {r}]"),
    }
}

fn param_type(port: &Port) -> String {
    match port.shape {
        [1, 1] => "f64".to_owned(),
        _ => format!("&{}", value_type(port)),
    }
}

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

/// How element `nz` of an output buffer is written.
fn output_access(port: &Port, nz: usize) -> String {
    match port.shape {
        [1, 1] => format!("{}[0]", port.name),
        _ => element_access(port, nz),
    }
}

/// The value an output buffer returns.
fn output_value(port: &Port) -> String {
    match port.shape {
        [1, 1] => format!("{}[0]", port.name),
        _ => port.name.clone(),
    }
}

/// Name of the work array that holds the temporaries. The leading underscore puts it outside
/// the IR's name space `[a-z][a-z0-9_]*`, so no port can collide with it.
const WORK: &str = "_w";

/// The Rust expression of one operation. The generated crate's `math` module supplies sin and
/// cos and `libm` the other functions, so the crate is `no_std`.
pub fn unary_expr(op: UnaryOp, a: &str) -> String {
    match op {
        UnaryOp::Neg => format!("-{a}"),
        UnaryOp::Sq => format!("{a} * {a}"),
        UnaryOp::Twice => format!("{a} + {a}"),
        UnaryOp::Inv => format!("1.0_f64 / {a}"),
        UnaryOp::Copy => a.to_owned(),
        UnaryOp::Abs => format!("libm::fabs({a})"),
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
        | UnaryOp::Tanh => format!("libm::{}({a})", op.name()),
    }
}

/// See [`unary_expr`].
pub fn binary_expr(op: BinaryOp, a: &str, b: &str) -> String {
    match op {
        BinaryOp::Add => format!("{a} + {b}"),
        BinaryOp::Sub => format!("{a} - {b}"),
        BinaryOp::Mul => format!("{a} * {b}"),
        BinaryOp::Div => format!("{a} / {b}"),
        BinaryOp::Pow => format!("libm::pow({a}, {b})"),
        BinaryOp::Atan2 => format!("libm::atan2({a}, {b})"),
        BinaryOp::Min => format!("libm::fmin({a}, {b})"),
        BinaryOp::Max => format!("libm::fmax({a}, {b})"),
    }
}

/// An instruction as printed: the IR's, plus the fused forms the optimisation passes create.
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
/// With FMA a pair is one pass of 128-bit instructions instead of two; without it, two calls of
/// `math::sincos`, as before. An odd count's last angle stays a plain `math::sincos`.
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

/// Work-array slots for the SSA temporaries: a linear scan that frees a temporary's slot after
/// its last read and hands out the lowest free slot, so the work array stays small (LLVM keeps
/// it in registers) and the output does not depend on how CasADi numbered its work vector.
fn allocate_slots(instructions: &[Op]) -> (BTreeMap<usize, usize>, usize) {
    let mut last_use: BTreeMap<usize, usize> = BTreeMap::new();
    for (k, instr) in instructions.iter().enumerate() {
        for t in reads(instr) {
            last_use.insert(t, k);
        }
    }
    let mut slot_of = BTreeMap::new();
    let mut free: BTreeSet<usize> = BTreeSet::new();
    let mut len = 0;
    for (k, instr) in instructions.iter().enumerate() {
        for t in reads(instr) {
            if last_use.get(&t) == Some(&k) {
                free.insert(slot_of[&t]);
            }
        }
        let outs = defines(instr);
        let mut never_read = Vec::new();
        for out in outs {
            let slot = free.pop_first().unwrap_or_else(|| {
                len += 1;
                len - 1
            });
            slot_of.insert(out, slot);
            if !last_use.contains_key(&out) {
                never_read.push(slot);
            }
        }
        free.extend(never_read); // after all outputs of this op have their own slot
    }
    (slot_of, len)
}

fn reads(op: &Op) -> Vec<usize> {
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

fn defines(op: &Op) -> Vec<usize> {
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

/// The buffer an output is written into; a scalar uses a one-element array.
fn output_decl(port: &Port) -> String {
    match port.shape {
        [1, 1] => format!("let mut {} = [0.0_f64; 1];", port.name),
        [r, 1] => format!("let mut {} = [0.0_f64; {r}];", port.name),
        [r, c] => format!("let mut {} = [[0.0_f64; {c}]; {r}];", port.name),
    }
}

/// The view of one validated function.
pub fn function_view(f: &Function) -> FnView {
    let ops = fuse_mul_add(batch_sincos(fuse_sincos(&f.instructions)));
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
    let (slot_of, work_len) = allocate_slots(&ops);
    let w = |t: usize| format!("{WORK}[{}]", slot_of[&t]);
    let mut decls = Vec::new();
    if work_len > 0 {
        decls.push(format!("let mut {WORK} = [0.0_f64; {work_len}];"));
    }
    decls.extend(f.outputs.iter().map(output_decl));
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
            Instr::Const { value, out } => (w(out), f64_literal(value)),
            Instr::Unary { op, arg, out } => {
                let e = unary_expr(op, &w(arg));
                (w(out), e)
            }
            Instr::Binary { op, lhs, rhs, out } => {
                let e = binary_expr(op, &w(lhs), &w(rhs));
                (w(out), e)
            }
            Instr::Output { output, nz, arg } => (output_access(&f.outputs[output], nz), w(arg)),
        };
        stmts.push(StmtView { lhs, expr });
    }
    let values: Vec<String> = f.outputs.iter().map(output_value).collect();
    let (ret_ty, ret) = if f.outputs.len() == 1 {
        (value_type(&f.outputs[0]), values[0].clone())
    } else {
        let tys: Vec<String> = f.outputs.iter().map(value_type).collect();
        (format!("({})", tys.join(", ")), format!("({})", values.join(", ")))
    };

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
        params: f.inputs.iter().map(|p| ParamView { name: p.name.clone(), ty: param_type(p) }).collect(),
        ret_ty,
        unused: f.inputs.iter().zip(&read).filter(|(_, r)| !**r).map(|(p, _)| p.name.clone()).collect(),
        decls,
        stmts,
        ret,
    }
}

fn matrix_const(doc: &str, name: &str, m: &[Vec<f64>]) -> ConstView {
    let rows: Vec<String> = m
        .iter()
        .map(|row| format!("[{}]", row.iter().map(|x| f64_literal(*x)).collect::<Vec<_>>().join(", ")))
        .collect();
    let (r, c) = (m.len(), m.first().map_or(0, Vec::len));
    ConstView {
        doc: vec![doc.to_owned()],
        name: name.to_owned(),
        ty: format!("[[f64; {c}]; {r}]"),
        value: format!("[{}]", rows.join(", ")),
    }
}

fn vector_const(doc: &str, name: &str, v: &[f64]) -> ConstView {
    ConstView {
        doc: vec![doc.to_owned()],
        name: name.to_owned(),
        ty: format!("[f64; {}]", v.len()),
        value: format!("[{}]", v.iter().map(|x| f64_literal(*x)).collect::<Vec<_>>().join(", ")),
    }
}

fn controller_constants(c: &Constants) -> Vec<ConstView> {
    vec![
        matrix_const("Position gain K_p of eq. (7), symmetric positive definite (unit 1/s^2).", "KP", &c.kp),
        matrix_const("Velocity gain K_v of eq. (7), symmetric positive definite (unit 1/s).", "KV", &c.kv),
        matrix_const("Lyapunov weight Q (2n x 2n) in P A + A^T P = -Q.", "Q", &c.q),
        matrix_const("Performance weight W on x = [e; ed] in z = [W x; sqrt(r) u].", "W", &c.w),
        ConstView {
            doc: vec![
                "Control weight r of the H-infinity law: u = (1/r) M(q)^-1 (P21 e + P22 ed).".to_owned(),
                "r = 1 is the paper's eq. (8) exactly; smaller r gives a stronger auxiliary input.".to_owned(),
            ],
            name: "R".to_owned(),
            ty: "f64".to_owned(),
            value: f64_literal(c.r),
        },
        matrix_const("Lyapunov matrix P: the solution of P A + A^T P = -Q, A = [[0, I], [-K_p, -K_v]].", "P", &c.p),
    ]
}

fn scalar_const(doc: Vec<String>, name: &str, x: f64) -> ConstView {
    ConstView { doc, name: name.to_owned(), ty: "f64".to_owned(), value: f64_literal(x) }
}

const ASSUMPTIONS: &str = "Assumes the plant has the controller's M, C and G, w in L2 and zero initial error.";

fn certificate_constants(c: &crate::ir::Certificate) -> Vec<ConstView> {
    let how = match (c.resolution, c.starts) {
        (Some(res), _) => format!("{} ({res} points per free angle).", c.method),
        (None, Some(starts)) => format!("{} ({starts} starts).", c.method),
        _ => format!("{}.", c.method),
    };
    vec![
        scalar_const(
            vec![
                "beta* = sup_q lambda_max(R P2^T M(q)^-2 P2 R), R = (Q - W^T W)^(-1/2), P2 = [P21 P22].".to_owned(),
                format!("Computed by {how}"),
            ],
            "BETA_STAR",
            c.beta_star,
        ),
        vector_const("The configuration where BETA_STAR is attained (unit rad).", "BETA_STAR_AT", &c.maximiser),
        scalar_const(
            vec![
                "Certified L2 gain of the H-infinity law (9) from w to z = [W x; sqrt(r) u], x = [e; ed]:".to_owned(),
                "gamma* = (1/r + 1/beta*)^(-1/2), so that int |z|^2 dt <= gamma*^2 int |w|^2 dt (units: rad and"
                    .to_owned(),
                format!("rad/s of error per N m of disturbance). {ASSUMPTIONS}"),
            ],
            "GAMMA_STAR",
            c.gamma_star,
        ),
        scalar_const(
            vec![
                "The same storage function's L2-gain bound for computed torque (7) alone (u = 0):".to_owned(),
                format!("gamma_ctc* = sqrt(beta*). {ASSUMPTIONS}"),
            ],
            "GAMMA_CTC_STAR",
            c.gamma_ctc_star,
        ),
    ]
}

fn sampling_constants(s: &crate::ir::Sampling) -> Vec<ConstView> {
    vec![
        scalar_const(
            vec![
                "Fastest rate of the linearised error system with the H-infinity law, max over the sampled q (unit 1/s)."
                    .to_owned(),
            ],
            "FASTEST_RATE",
            s.fastest_rate,
        ),
        scalar_const(
            vec![
                "The longest zero-order-hold control period for which the sampled error system is stable at".to_owned(),
                "every sampled configuration (unit s). Sampling slower than this makes the loop unstable.".to_owned(),
            ],
            "MAX_CONTROL_PERIOD",
            s.max_period,
        ),
        vector_const("The configuration that limits MAX_CONTROL_PERIOD (unit rad).", "MAX_CONTROL_PERIOD_AT", &s.max_period_at),
        scalar_const(
            vec!["The largest RK4 step that keeps the fastest mode stable (unit s); accuracy may need less.".to_owned()],
            "RK4_STEP_MAX",
            s.rk4_step,
        ),
    ]
}

/// The view of a whole module. `display_path` is the IR file as the banner names it.
pub fn module_view(
    ir: &Ir,
    interface: Option<&Interface>,
    display_path: &str,
    regenerate: &str,
    template: &str,
    math: String,
) -> ModuleView {
    let short_hash: String = ir.input_hash.chars().take(16).collect();
    let banner = vec![
        format!("Generated by hinfgen-codegen from `{display_path}` with the template `{template}`."),
        format!("Source: `{}` (input hash {short_hash}, CasADi {}).", ir.source, ir.generator.casadi),
        match &ir.arm {
            Some(_) => format!("Do not edit by hand: change the arm file and run `{regenerate}`."),
            None => format!("Do not edit by hand: run `{regenerate}`."),
        },
    ];
    let mut doc = Vec::new();
    let mut constants = Vec::new();
    if let (Some(arm), Some(c), Some(cert)) = (&ir.arm, &ir.constants, &ir.certificate) {
        doc.push(String::new());
        doc.push(match (arm.model, arm.gravity.reference) {
            (Model::Planar, Some(reference)) => format!(
                "Arm `{}`: {} planar revolute links, {} angles, gravity {} m/s^2 with angle 0 pointing {}.",
                arm.name,
                arm.n,
                arm.angles.name(),
                arm.gravity.magnitude,
                reference.name()
            ),
            _ => format!(
                "Arm `{}`: a serial chain of {} joints from a URDF, gravity {:?} m/s^2 in the base frame.",
                arm.name,
                arm.n,
                arm.gravity.vector.unwrap_or_default()
            ),
        });
        constants.push(ConstView {
            doc: vec!["The arm's name (its arm file's stem).".to_owned()],
            name: "NAME".to_owned(),
            ty: "&str".to_owned(),
            value: format!("{:?}", arm.name),
        });
        constants.push(ConstView {
            doc: vec!["Number of joints.".to_owned()],
            name: "N".to_owned(),
            ty: "usize".to_owned(),
            value: arm.n.to_string(),
        });
        let names: Vec<String> = arm.joints.iter().map(|j| format!("{:?}", j.name)).collect();
        constants.push(ConstView {
            doc: vec!["The joints' names, in chain order.".to_owned()],
            name: "JOINTS".to_owned(),
            ty: format!("[&str; {}]", arm.n),
            value: format!("[{}]", names.join(", ")),
        });
        for p in &arm.parameters {
            let doc = format!("Nominal {} (unit {}).", p.doc, p.unit);
            constants.push(if p.size == 1 {
                vector_const(&doc, &p.name.to_uppercase(), &p.nominal.iter().map(|row| row[0]).collect::<Vec<_>>())
            } else {
                matrix_const(&doc, &p.name.to_uppercase(), &p.nominal)
            });
        }
        let effort: Vec<String> =
            arm.joints.iter().map(|j| j.effort.map_or_else(|| "f64::INFINITY".to_owned(), f64_literal)).collect();
        constants.push(ConstView {
            doc: vec!["Torque limit of each joint (unit N m); infinite where the arm file sets none.".to_owned()],
            name: "EFFORT".to_owned(),
            ty: format!("[f64; {}]", arm.n),
            value: format!("[{}]", effort.join(", ")),
        });
        let per_joint = |f: fn(&crate::ir::JointInfo) -> Option<f64>| -> Vec<f64> {
            arm.joints.iter().map(|j| f(j).unwrap_or(0.0)).collect()
        };
        constants.push(vector_const(
            "Viscous friction of each joint from the URDF's `<dynamics damping>` (unit N m s/rad); 0 where none.",
            "DAMPING",
            &per_joint(|j| j.damping),
        ));
        constants.push(vector_const(
            "Coulomb friction of each joint from the URDF's `<dynamics friction>` (unit N m); 0 where none.",
            "FRICTION",
            &per_joint(|j| j.friction),
        ));
        constants.push(ConstView {
            doc: vec!["Gravitational acceleration of the model (unit m/s^2).".to_owned()],
            name: "GRAVITY".to_owned(),
            ty: "f64".to_owned(),
            value: f64_literal(arm.gravity.magnitude),
        });
        constants.push(scalar_const(
            vec!["An upper bound on the distance from the first joint to any centre of mass (unit m).".to_owned()],
            "REACH",
            arm.reach,
        ));
        constants.push(ConstView {
            doc: vec!["Whether q are relative joint angles (true) or absolute link angles (false).".to_owned()],
            name: "RELATIVE_ANGLES".to_owned(),
            ty: "bool".to_owned(),
            value: (arm.angles == Angles::Relative).to_string(),
        });
        if let (Some(offset), Some(reference)) = (arm.angle_offset, arm.gravity.reference) {
            constants.push(ConstView {
                doc: vec![
                    format!(
                        "Angle zero points {}: a point at distance d along a link at absolute angle θ",
                        reference.name()
                    ),
                    "sits at height d cos(θ + ANGLE_OFFSET) (unit rad).".to_owned(),
                ],
                name: "ANGLE_OFFSET".to_owned(),
                ty: "f64".to_owned(),
                value: f64_literal(offset),
            });
        }
        constants.extend(controller_constants(c));
        constants.extend(certificate_constants(cert));
        if let Some(s) = &ir.sampling {
            constants.extend(sampling_constants(s));
        }
    }
    let arm = match (&ir.arm, interface) {
        (Some(a), Some(i)) => Some(arm_impl_view(ir, i, &camel_case(&a.name))),
        _ => None,
    };
    ModuleView { banner, doc, constants, functions: ir.functions.iter().map(function_view).collect(), math, arm }
}
