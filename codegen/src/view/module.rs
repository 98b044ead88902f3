//! The view of one module (an arm's constants, functions and `Arm` impl, or a fixture's
//! functions) and of the crate's `Arm` trait and parameter structs.

use super::constants::{const_view, trait_const_type};
use super::function::function_view;
use super::structs::{
    ArmImplView, DesignStructView, FieldView, FlatView, ImplMethodView, ModuleView, ParamStructView, ParamView,
    SingleView, TraitConstView, TraitMethodView, TraitView,
};
use super::types::{self, Scalar};
use crate::interface::{Arg, Interface, Kind, Method, TraitConst};
use crate::ir::{Ir, Model, Port};
use crate::names::camel_case;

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
            Arg::Design(_) => ParamView {
                name: "design".to_owned(),
                ty: format!("&crate::{}<{n}>", crate::names::facts().design.name),
            },
        })
        .collect()
}

/// The trait of a crate whose arms all provide `consts` and `methods`, and the parameter struct of
/// each model (`models`: one interface per model).
pub fn trait_view<'a>(
    consts: &[TraitConst],
    methods: &[Method],
    first_design: Option<&[crate::interface::DesignField]>,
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
    let design = first_design.filter(|d| !d.is_empty()).map(|fields| DesignStructView {
        name: crate::names::facts().design.name.clone(),
        doc: crate::names::facts().design.doc.clone(),
        fields: fields
            .iter()
            .map(|d| FieldView {
                name: d.name.clone(),
                doc: if d.unit == "-" {
                    format!("{}.", upper_first(&d.doc))
                } else {
                    format!("{} (unit {}).", upper_first(&d.doc), d.unit)
                },
                ty: types::kind_value(d.kind, "N"),
                size: 1,
            })
            .collect(),
    });
    TraitView {
        design,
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

/// How output `i` of a typed tuple result `y` is stored into `out[a..b]`, matrices column-major
/// or (`rows`) row-major.
fn store_part(kind: Kind, i: usize, a: usize, b: usize, rows: bool) -> String {
    match kind {
        Kind::Scalar => format!("out[{a}] = y.{i};"),
        Kind::Vector => format!("out[{a}..{b}].copy_from_slice(&y.{i});"),
        Kind::Matrix | Kind::Rows(_) if rows => format!("crate::flat::store_rows(&y.{i}, &mut out[{a}..{b}]);"),
        Kind::Matrix | Kind::Rows(_) => format!("crate::flat::store_matrix(&y.{i}, &mut out[{a}..{b}]);"),
    }
}

/// `Function::call_rows` of a call: `None` when no output is a matrix (the layouts agree),
/// else a closure storing the matrices row-major.
fn call_rows(call: &str, kinds: &[Kind], store_rows: &str) -> String {
    if kinds.iter().any(|k| matches!(k, Kind::Matrix | Kind::Rows(_))) {
        format!("Some(|inputs, out| {{ let y = {call}; {store_rows} }})")
    } else {
        "None".to_owned()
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
    let mut tuple_flat = Vec::new();
    for (m, f) in interface.methods.iter().zip(&ir.functions) {
        let mut call_args = Vec::new();
        for a in &m.args {
            match a {
                Arg::Port { name, .. } => call_args.push(name.clone()),
                Arg::Params => call_args.extend(interface.params.iter().map(|p| format!("&p.{}", p.name))),
                Arg::Design(fields) => call_args.extend(fields.iter().map(|(name, kind)| match kind {
                    Kind::Scalar => format!("design.{name}"),
                    _ => format!("&design.{name}"),
                })),
            }
        }
        methods.push(ImplMethodView {
            name: m.name.clone(),
            params: method_params(&m.args, &nn, &format!("crate::{params_type}<{nn}>")),
            ret_ty: ret_type(&m.outputs, &nn),
            call_args,
        });
        // Every function is callable by name: those with one output in `FUNCTIONS`, those with
        // several (the closed-loop functions) in `TUPLE_FUNCTIONS`, outputs concatenated.
        let kinds: Vec<Kind> = f.inputs.iter().filter_map(|p| Kind::of(p.shape, n)).collect();
        let args: Vec<String> = kinds.iter().enumerate().map(|(k, kind)| load(*kind, k)).collect();
        let call = format!("{}({})", f.name, args.join(", "));
        let view = |stored: String, stored_rows: String| FlatView {
            name: f.name.clone(),
            inputs: f.inputs.iter().map(|p| p.name.clone()).collect(),
            input_lens: f.inputs.iter().map(Port::numel).collect(),
            outputs: f.outputs.iter().map(|p| p.name.clone()).collect(),
            output_len: f.outputs.iter().map(Port::numel).sum(),
            benchmark: f.benchmark,
            call_rows: call_rows(&call, &m.outputs, &stored_rows),
            call: call.clone(),
            store: stored,
        };
        if let [out] = &m.outputs[..] {
            flat.push(view(store(*out).to_owned(), "crate::flat::store_rows(&y, out);".to_owned()));
        } else {
            let parts = |rows: bool| {
                let mut start = 0;
                let parts: Vec<String> = m
                    .outputs
                    .iter()
                    .zip(&f.outputs)
                    .enumerate()
                    .map(|(i, (kind, port))| {
                        let (a, b) = (start, start + port.numel());
                        start = b;
                        store_part(*kind, i, a, b, rows)
                    })
                    .collect();
                parts.join(" ")
            };
            tuple_flat.push(view(parts(false), parts(true)));
        }
    }
    let nominal = interface.params.iter().map(|p| (p.name.clone(), p.name.to_uppercase())).collect();
    let design = interface.design.iter().map(|d| (d.name.clone(), d.name.to_uppercase())).collect();
    let consts = interface.consts.iter().map(|c| (c.name.clone(), trait_const_type(c, &nn))).collect();
    ArmImplView {
        type_name: type_name.to_owned(),
        n,
        params_type: params_type.to_owned(),
        nominal,
        design_type: crate::names::facts().design.name.clone(),
        design,
        consts,
        methods,
        flat,
        tuple_flat,
    }
}

/// A generated module's banner: what rendered it from which IR with which template, the IR's
/// source and input hash, and how to regenerate it.
fn banner(ir: &Ir, display_path: &str, regenerate: &str, template: &str) -> Vec<String> {
    let short_hash: String = ir.input_hash.chars().take(16).collect();
    vec![
        format!("Generated by hinfgen-codegen from `{display_path}` with the template `{template}`."),
        format!("Source: `{}` (input hash {short_hash}, CasADi {}).", ir.source, ir.generator.casadi),
        match &ir.arm {
            Some(_) => format!("Do not edit by hand: change the arm file and run `{regenerate}`."),
            None => format!("Do not edit by hand: run `{regenerate}`."),
        },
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
    let banner = banner(ir, display_path, regenerate, template);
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
    ModuleView {
        banner,
        doc,
        constants,
        functions: ir.functions.iter().map(|f| function_view(f, Scalar::F64)).collect(),
        math,
        arm,
    }
}

/// How a flat column-major slice is loaded as a single-precision argument (each value rounded
/// once), and how a single-precision result is stored, widened exactly.
fn load_f32(kind: Kind, k: usize) -> String {
    match kind {
        Kind::Scalar => format!("inputs[{k}][0] as f32"),
        Kind::Vector => format!("&crate::flat::vector_f32(inputs[{k}])"),
        Kind::Matrix | Kind::Rows(_) => format!("&crate::flat::matrix_f32(inputs[{k}])"),
    }
}

fn store_f32(kind: Kind) -> &'static str {
    match kind {
        Kind::Scalar => "out[0] = f64::from(y);",
        Kind::Vector => "crate::flat::store_vector_f32(&y, out);",
        Kind::Matrix | Kind::Rows(_) => "crate::flat::store_matrix_f32(&y, out);",
    }
}

/// The view of an arm crate's `single` module: the IR's functions marked `single` printed in
/// f32, with the arm's `FUNCTIONS` table over those of one output (f64 in and out, rounded to f32
/// on the way in).
pub fn single_view(ir: &Ir, interface: &Interface, display_path: &str, regenerate: &str, math: String) -> SingleView {
    let n = ir.arm.as_ref().map_or(0, |a| a.n);
    let banner = banner(ir, display_path, regenerate, crate::render::SINGLE_TEMPLATE);
    let mut doc = vec![
        String::new(),
        "The arm's functions in single precision (cargo feature `f32`), for FPUs without double".to_owned(),
        "precision: the same IR as the crate root's, every operation in f32, every constant rounded".to_owned(),
        "once from the IR's f64, sin and cos by `math::single::sincos`. Their error against the f64".to_owned(),
        "functions is measured, and bounded, by `make f32-error` (docs/f32-error.md).".to_owned(),
    ];
    let f64_only: Vec<String> = ir.functions.iter().filter(|f| !f.single).map(|f| format!("`{}`", f.name)).collect();
    if !f64_only.is_empty() {
        doc.push(String::new());
        let mut line = "Not here, f64 only (the IR's `single` flag; nothing runs them in f32):".to_owned();
        for (k, name) in f64_only.iter().enumerate() {
            let word = format!("{name}{}", if k + 1 == f64_only.len() { "." } else { "," });
            if line.len() + 1 + word.len() > 96 {
                doc.push(std::mem::take(&mut line));
            } else {
                line.push(' ');
            }
            line.push_str(&word);
        }
        doc.push(line);
    }
    let mut flat = Vec::new();
    for (m, f) in interface.methods.iter().zip(&ir.functions) {
        if let ([out], [port]) = (&m.outputs[..], &f.outputs[..])
            && f.single
        {
            let kinds: Vec<Kind> = f.inputs.iter().filter_map(|p| Kind::of(p.shape, n)).collect();
            let args: Vec<String> = kinds.iter().enumerate().map(|(k, kind)| load_f32(*kind, k)).collect();
            flat.push(FlatView {
                name: f.name.clone(),
                inputs: f.inputs.iter().map(|p| p.name.clone()).collect(),
                input_lens: f.inputs.iter().map(Port::numel).collect(),
                outputs: vec![port.name.clone()],
                call_rows: "None".to_owned(),
                output_len: port.numel(),
                benchmark: f.benchmark,
                call: format!("{}({})", f.name, args.join(", ")),
                store: store_f32(*out).to_owned(),
            });
        }
    }
    SingleView {
        banner,
        doc,
        math,
        functions: ir.functions.iter().filter(|f| f.single).map(|f| function_view(f, Scalar::F32)).collect(),
        flat,
    }
}

/// The view of an arm crate's `lanes` module: its closed-loop functions on two f64 lanes, one
/// plant per lane, each lane the same operations as the f64 function's (so the same bits).
pub fn lanes_view(ir: &Ir, display_path: &str, regenerate: &str, math: String) -> SingleView {
    let n = ir.arm.as_ref().map_or(0, |a| a.n);
    let closed: Vec<&crate::ir::Function> = ir.functions.iter().filter(|f| f.lanes).collect();
    let flat = closed
        .iter()
        .map(|f| {
            let args: Vec<String> = f
                .inputs
                .iter()
                .enumerate()
                .map(|(k, p)| match Kind::of(p.shape, n) {
                    Some(Kind::Scalar) | None => format!("math::scalar(inputs, {k})"),
                    Some(Kind::Vector) => format!("&math::vector(inputs, {k})"),
                    Some(Kind::Matrix | Kind::Rows(_)) => format!("&math::matrix(inputs, {k})"),
                })
                .collect();
            let mut start = 0;
            let store: Vec<String> = f
                .outputs
                .iter()
                .enumerate()
                .map(|(i, p)| {
                    let s = format!("math::store(&y.{i}, &mut out, {start});");
                    start += p.numel();
                    s
                })
                .collect();
            FlatView {
                name: f.name.clone(),
                inputs: f.inputs.iter().map(|p| p.name.clone()).collect(),
                input_lens: f.inputs.iter().map(Port::numel).collect(),
                outputs: f.outputs.iter().map(|p| p.name.clone()).collect(),
                output_len: f.outputs.iter().map(Port::numel).sum(),
                benchmark: f.benchmark,
                call: format!("{}({})", f.name, args.join(", ")),
                store: store.join(" "),
                call_rows: "None".to_owned(),
            }
        })
        .collect();
    let banner = banner(ir, display_path, regenerate, crate::render::LANES_TEMPLATE);
    let doc = vec![
        String::new(),
        "The closed-loop functions on two plants at once (cargo feature `lanes`): every argument and".to_owned(),
        "result is a `math::F64x2`, one plant per lane, and each lane is computed by the operations".to_owned(),
        "of the crate root's function in the same order, so it is that function's result bit for bit.".to_owned(),
        "`make bench-sweep` measures whether the lanes pay (docs/bench-sweep.md).".to_owned(),
    ];
    SingleView { banner, doc, math, functions: closed.iter().map(|f| function_view(f, Scalar::F64x2)).collect(), flat }
}
