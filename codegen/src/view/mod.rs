//! View structs: everything the templates print, already decided and formatted.
//!
//! Templates only loop and insert. Every choice (types, access paths, literal formatting,
//! which inputs are unused, doc text) is made here, once, or in design/ where the IR records it
//! (the module constants' names, values and docs: the IR's `exports`). [`function`] prints the
//! functions the [`crate::lower`] passes produce, and [`constants`] the exports.

pub mod constants;
pub mod function;
pub mod types;

pub use function::{binary_expr, function_view, unary_expr};

use crate::interface::{Arg, Interface, Kind, Method, TraitConst};
use crate::ir::{Ir, Model, Port};
use crate::names::camel_case;
use constants::{const_view, trait_const_type};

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
    /// The trait's constants: (name, type); each is the module constant of its name.
    pub consts: Vec<(String, String)>,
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
    pub consts: Vec<TraitConstView>,
    pub methods: Vec<TraitMethodView>,
}

/// One constant of the trait.
#[derive(Debug, Clone)]
pub struct TraitConstView {
    pub doc: String,
    pub name: String,
    pub ty: String,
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
        [one] => types::kind_value(*one, n),
        many => format!("({})", many.iter().map(|k| types::kind_value(*k, n)).collect::<Vec<_>>().join(", ")),
    }
}

/// The arguments of a method; `params_ty` is the type of the parameter argument.
fn method_params(args: &[Arg], n: &str, params_ty: &str) -> Vec<ParamView> {
    args.iter()
        .map(|a| match a {
            Arg::Port { name, kind } => ParamView { name: name.clone(), ty: types::kind_argument(*kind, n) },
            Arg::Params => ParamView { name: "p".to_owned(), ty: format!("&{params_ty}") },
        })
        .collect()
}

/// The trait of a crate whose arms all provide `consts` and `methods`, and the parameter struct of
/// each model (`models`: one interface per model).
pub fn trait_view<'a>(
    consts: &[TraitConst],
    methods: &[Method],
    models: impl Iterator<Item = &'a Interface>,
) -> TraitView {
    let param_structs = models
        .map(|i| ParamStructView {
            name: i.model.params_type().to_owned(),
            doc: i.model.params_doc().to_owned(),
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
        consts: consts
            .iter()
            .map(|c| TraitConstView { doc: c.doc.clone(), name: c.name.clone(), ty: trait_const_type(c, "N") })
            .collect(),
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
    let consts = interface.consts.iter().map(|c| (c.name.clone(), trait_const_type(c, &nn))).collect();
    ArmImplView {
        type_name: type_name.to_owned(),
        n,
        params_type: params_type.to_owned(),
        nominal,
        consts,
        methods,
        flat,
    }
}

/// A Rust `f64` literal that parses back to exactly `x` (shortest round-trip form).
pub fn f64_literal(x: f64) -> String {
    // Debug prints the shortest digits that round-trip, always with a '.' or an exponent.
    format!("{x:?}_f64")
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
    if let Some(arm) = &ir.arm {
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
    }
    let constants = ir.exports.iter().map(const_view).collect();
    let arm = match (&ir.arm, interface) {
        (Some(a), Some(i)) => Some(arm_impl_view(ir, i, &camel_case(&a.name))),
        _ => None,
    };
    ModuleView { banner, doc, constants, functions: ir.functions.iter().map(function_view).collect(), math, arm }
}
