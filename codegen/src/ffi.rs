//! The C ABI of the generated arms: IR → the Rust source of the `hinfgen-ffi` crate
//! (`ffi/src/`), its C header (`ffi/include/hinfgen.h`) and the header-only C++17 wrapper
//! (`ffi/include/hinfgen.hpp`), all three rendered from one view per arm so that the Rust
//! signatures and the C declarations cannot drift apart.
//!
//! Every IR function becomes `hinfgen_<arm>_<function>`: arrays by pointer, flat and row-major
//! (an n x n matrix is `n * n` doubles, element (i, j) at `i * n + j`; a parameter of k values
//! per joint is `n * k` doubles, joint i's block at `i * k`), scalars by value, outputs last,
//! and an `int32_t` status. The torque laws (the functions of the controller's signals and the
//! design) also become a per-arm controller struct with `_init` and `_update`.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use askama::Template;

use crate::commit;
use crate::interface::{self, Interface, Kind};
use crate::ir::{self, ElementType, Function, Ir, Port};
use crate::names;
use crate::render::{self, RenderError};

/// The templates as the banners name them.
pub const LIB_TEMPLATE: &str = "codegen/templates/ffi_lib.rs";
pub const MODULE_TEMPLATE: &str = "codegen/templates/ffi_module.rs";
pub const HEADER_TEMPLATE: &str = "codegen/templates/ffi.h";
pub const CPP_TEMPLATE: &str = "codegen/templates/ffi.hpp";

/// The signals of the controller's update, in order: a law the controller can run takes exactly
/// these, then the design, and returns one torque vector.
pub const SIGNALS: [&str; 5] = ["q", "qd", "q_ref", "qd_ref", "qdd_ref"];
/// The law a controller starts with, when the arm has it (else the first law).
pub const DEFAULT_LAW: &str = "hinf_torque";
/// The module constants exported as C arrays or numbers (f64 n-vectors and scalars).
pub const EXPORTED: [&str; 6] = ["EFFORT", "Q_MIN", "Q_MAX", "QD_MAX", "GAMMA_STAR", "MAX_CONTROL_PERIOD"];

/// The status codes: (C name suffix, value, meaning). The Rust and C spellings come from here.
pub const STATUS: [(&str, i32, &str); 5] = [
    ("OK", 0, "success: every output was written"),
    ("ERR_NULL", 1, "a pointer argument is null; nothing was written"),
    ("ERR_ALIGN", 2, "a pointer argument is not aligned to 8 bytes; nothing was written"),
    ("ERR_LAW", 3, "the controller's `law` is none of the HINFGEN_LAW_* values; nothing was written"),
    ("ERR_EFFORT", 4, "a controller effort limit is not > 0 (or is NaN); nothing was written"),
];

/// One argument of an exported function, in every spelling.
#[derive(Debug, Clone)]
pub struct ArgView {
    pub name: String,
    /// The Rust parameter type (`*const [f64; 6]`, `f64`, ...).
    pub rust_ty: String,
    /// The C parameter (`const double q[6]`, `double r`, ...).
    pub c_param: String,
    /// The C++ parameter (`const Vector& q`, `double r`, ...).
    pub cpp_param: String,
    /// How the C++ wrapper passes it on (`q.data()`, `r`).
    pub cpp_pass: String,
    /// The header's doc line.
    pub doc: String,
}

/// One exported function.
#[derive(Debug, Clone)]
pub struct FnView {
    /// `hinfgen_<arm>_<function>`.
    pub symbol: String,
    /// The generated function's name.
    pub name: String,
    /// Its one-line summary.
    pub summary: String,
    /// Inputs, then outputs.
    pub args: Vec<ArgView>,
    /// The Rust body inside `crate::status(|| { ... })`, one statement per line.
    pub body: Vec<String>,
    /// The C++ wrapper: its return type, parameters, local output declarations and return.
    pub cpp_ret: String,
    pub cpp_params: Vec<String>,
    pub cpp_locals: Vec<String>,
    pub cpp_return: String,
    /// The C++ call's arguments.
    pub cpp_call: Vec<String>,
}

/// A module constant exported as a C object.
#[derive(Debug, Clone)]
pub struct StaticView {
    /// The module constant (`Q_MIN`).
    pub name: String,
    /// `hinfgen_<arm>_q_min`.
    pub symbol: String,
    pub rust_ty: String,
    pub c_decl: String,
    /// The C++ accessor's name and return type.
    pub cpp_name: String,
    pub cpp_ty: String,
    /// Whether it is an n-vector (else a scalar).
    pub vector: bool,
    pub doc: String,
}

/// A field of the controller struct.
#[derive(Debug, Clone)]
pub struct FieldView {
    pub name: String,
    pub rust_ty: String,
    pub c_decl: String,
    pub doc: String,
    /// Its default in Rust (`arm::DESIGN.kp`).
    pub rust_default: String,
}

/// A law the controller runs.
#[derive(Debug, Clone)]
pub struct LawView {
    /// The generated function.
    pub name: String,
    /// `HINFGEN_LAW_<NAME>` in C, `LAW_<NAME>` in Rust.
    pub constant: String,
    pub value: i32,
    pub summary: String,
    /// The Rust call of the law from the controller's fields and the signals.
    pub call: String,
}

/// Everything one arm's files print.
#[derive(Debug, Clone)]
pub struct ArmFfiView {
    pub module: String,
    /// The C++ class name.
    pub type_name: String,
    pub n: usize,
    pub upper: String,
    pub summary: String,
    pub statics: Vec<StaticView>,
    pub functions: Vec<FnView>,
    pub fields: Vec<FieldView>,
    pub laws: Vec<LawView>,
    /// The default law's Rust constant.
    pub default_law: String,
    pub default_law_c: String,
}

/// The crate-wide part: the laws' numbering and the status codes.
#[derive(Debug, Clone)]
pub struct CommonView {
    /// (C name, value, meaning).
    pub statuses: Vec<(String, i32, String)>,
    /// (C constant, value, summary) of every law, shared by all arms.
    pub laws: Vec<(String, i32, String)>,
}

#[derive(Template)]
#[template(path = "ffi_module.rs", escape = "none")]
struct ModuleTemplate<'a> {
    banner: &'a [String],
    a: &'a ArmFfiView,
}

#[derive(Template)]
#[template(path = "ffi_lib.rs", escape = "none")]
struct LibTemplate<'a> {
    banner: &'a [String],
    arms: &'a [ArmFfiView],
    common: &'a CommonView,
}

#[derive(Template)]
#[template(path = "ffi_arm.h", escape = "none")]
struct ArmHeaderTemplate<'a> {
    a: &'a ArmFfiView,
}

#[derive(Template)]
#[template(path = "ffi.h", escape = "none")]
struct HeaderTemplate<'a> {
    banner: &'a [String],
    arms: &'a [ArmFfiView],
    common: &'a CommonView,
    blocks: &'a [String],
}

#[derive(Template)]
#[template(path = "ffi_arm.hpp", escape = "none")]
struct ArmCppTemplate<'a> {
    a: &'a ArmFfiView,
}

#[derive(Template)]
#[template(path = "ffi.hpp", escape = "none")]
struct CppTemplate<'a> {
    banner: &'a [String],
    arms: &'a [ArmFfiView],
    common: &'a CommonView,
    blocks: &'a [String],
}

fn shape_doc(kind: Kind, n: usize) -> String {
    match kind {
        Kind::Scalar => "scalar".to_owned(),
        Kind::Vector => format!("{n} values"),
        Kind::Matrix => format!("{n}x{n} row-major, {} values", n * n),
        Kind::Rows(k) => format!("{n}x{k} row-major ({k} per joint), {} values", n * k),
    }
}

fn numel(kind: Kind, n: usize) -> usize {
    match kind {
        Kind::Scalar => 1,
        Kind::Vector => n,
        Kind::Matrix => n * n,
        Kind::Rows(k) => n * k,
    }
}

/// The Rust type an array port points to (its generated function's type).
fn rust_array(kind: Kind, n: usize) -> String {
    match kind {
        Kind::Scalar => "f64".to_owned(),
        Kind::Vector => format!("[f64; {n}]"),
        Kind::Matrix => format!("[[f64; {n}]; {n}]"),
        Kind::Rows(k) => format!("[[f64; {k}]; {n}]"),
    }
}

/// The C++ type of a value of `kind`.
fn cpp_type(kind: Kind, n: usize) -> String {
    match kind {
        Kind::Scalar => "double".to_owned(),
        Kind::Vector => "Vector".to_owned(),
        Kind::Matrix => "Matrix".to_owned(),
        Kind::Rows(k) => format!("std::array<double, {}>", n * k),
    }
}

fn port_kind(f: &Function, p: &Port, n: usize) -> Result<Kind, String> {
    Kind::of(p.shape, n).ok_or_else(|| {
        format!("function {}: port {} has shape {:?}, which the C ABI cannot pass", f.name, p.name, p.shape)
    })
}

fn unit_text(unit: &str) -> String {
    if unit == "-" || unit.is_empty() { String::new() } else { format!(" [{unit}]") }
}

fn upper_first(s: &str) -> String {
    let mut c = s.chars();
    c.next().map(|f| f.to_uppercase().collect::<String>() + c.as_str()).unwrap_or_default()
}

/// The first sentence of a doc: up to a ". " before a capital letter (so "eq. (7)" stays whole).
fn summary(doc: &str) -> String {
    let chars: Vec<char> = doc.chars().collect();
    let end = (0..chars.len().saturating_sub(2))
        .find(|&k| chars[k] == '.' && chars[k + 1] == ' ' && chars[k + 2].is_uppercase())
        .unwrap_or(chars.len());
    chars[..end].iter().collect::<String>().trim_end_matches('.').to_owned() + "."
}

fn function_view(module: &str, f: &Function, n: usize) -> Result<FnView, String> {
    let mut args = Vec::new();
    let mut body = Vec::new();
    let mut call = Vec::new();
    let mut cpp_params = Vec::new();
    let mut cpp_call = Vec::new();
    for p in &f.inputs {
        let kind = port_kind(f, p, n)?;
        let doc = format!("{}{} ({})", p.doc, unit_text(&p.unit), shape_doc(kind, n));
        let name = &p.name;
        if kind == Kind::Scalar {
            args.push(ArgView {
                name: name.clone(),
                rust_ty: "f64".to_owned(),
                c_param: format!("double {name}"),
                cpp_param: format!("double {name}"),
                cpp_pass: name.clone(),
                doc,
            });
            call.push(name.clone());
        } else {
            args.push(ArgView {
                name: name.clone(),
                rust_ty: format!("*const {}", rust_array(kind, n)),
                c_param: format!("const double {name}[{}]", numel(kind, n)),
                cpp_param: format!("const {}& {name}", cpp_type(kind, n)),
                cpp_pass: format!("{name}.data()"),
                doc,
            });
            body.push(format!("let {name} = unsafe {{ crate::input({name}) }}?;"));
            call.push(name.clone());
        }
        cpp_params.push(args.last().map(|a| a.cpp_param.clone()).unwrap_or_default());
        cpp_call.push(args.last().map(|a| a.cpp_pass.clone()).unwrap_or_default());
    }
    let mut outs = Vec::new();
    let mut cpp_locals = Vec::new();
    for p in &f.outputs {
        let kind = port_kind(f, p, n)?;
        let name = &p.name;
        if f.inputs.iter().any(|i| &i.name == name) {
            return Err(format!("function {}: output {name} has an input's name", f.name));
        }
        let c_param =
            if kind == Kind::Scalar { format!("double *{name}") } else { format!("double {name}[{}]", numel(kind, n)) };
        args.push(ArgView {
            name: name.clone(),
            rust_ty: format!("*mut {}", rust_array(kind, n)),
            c_param,
            cpp_param: format!("{}& {name}", cpp_type(kind, n)),
            cpp_pass: if kind == Kind::Scalar { format!("&{name}") } else { format!("{name}.data()") },
            doc: format!("out: {}{} ({})", p.doc, unit_text(&p.unit), shape_doc(kind, n)),
        });
        body.push(format!("let {name} = crate::output({name})?;"));
        outs.push((name.clone(), kind));
        cpp_locals.push(if kind == Kind::Scalar {
            format!("double {name} = 0.0;")
        } else {
            format!("{} {name}{{}};", cpp_type(kind, n))
        });
        cpp_call.push(args.last().map(|a| a.cpp_pass.clone()).unwrap_or_default());
    }
    let names: Vec<&str> = outs.iter().map(|(o, _)| o.as_str()).collect();
    let pattern = if names.len() == 1 {
        format!("y_{}", names[0])
    } else {
        format!("({})", names.iter().map(|o| format!("y_{o}")).collect::<Vec<_>>().join(", "))
    };
    body.push(format!("let {pattern} = arm::{}({});", f.name, call.join(", ")));
    for (o, _) in &outs {
        body.push(format!("unsafe {{ {o}.write(y_{o}) }};"));
    }
    body.push("Ok(())".to_owned());
    // C++: one output is returned by value; several are written through references.
    let (cpp_ret, cpp_return) = match &outs[..] {
        [(o, kind)] => (cpp_type(*kind, n), o.clone()),
        _ => {
            cpp_params.extend(outs.iter().map(|(o, kind)| format!("{}& {o}", cpp_type(*kind, n))));
            cpp_locals.clear();
            ("void".to_owned(), String::new())
        }
    };
    Ok(FnView {
        symbol: format!("hinfgen_{module}_{}", f.name),
        name: f.name.clone(),
        summary: summary(&f.doc),
        args,
        body,
        cpp_ret,
        cpp_params,
        cpp_locals,
        cpp_return,
        cpp_call,
    })
}

/// The laws a controller can run: functions of exactly [`SIGNALS`] and the design, returning one
/// n-vector.
fn is_law(f: &Function, n: usize, design: &[String]) -> bool {
    let names: Vec<&str> = f.inputs.iter().map(|p| p.name.as_str()).collect();
    let want: Vec<&str> = SIGNALS.iter().copied().chain(design.iter().map(String::as_str)).collect();
    names == want
        && f.inputs.iter().take(SIGNALS.len()).all(|p| p.shape == [n, 1])
        && matches!(&f.outputs[..], [o] if o.shape == [n, 1])
}

fn arm_view(ir: &Ir, iface: &Interface) -> Result<ArmFfiView, String> {
    let arm = ir.arm.as_ref().ok_or("has no `arm` section")?;
    let n = arm.n;
    let module = arm.name.clone();
    let mut statics = Vec::new();
    for name in EXPORTED {
        let e = ir.export(name).ok_or_else(|| format!("exports: the C ABI exports {name}, which is missing"))?;
        let vector = match (e.ty, &e.shape[..]) {
            (ElementType::F64, []) => false,
            (ElementType::F64, [k]) if *k == n => true,
            _ => return Err(format!("exports: {name} must be an f64 scalar or {n}-vector to be exported to C")),
        };
        let lower = name.to_lowercase();
        let symbol = format!("hinfgen_{module}_{lower}");
        let doc = e.doc.join(" ");
        statics.push(StaticView {
            name: name.to_owned(),
            symbol: symbol.clone(),
            rust_ty: if vector { format!("[f64; {n}]") } else { "f64".to_owned() },
            c_decl: if vector {
                format!("extern const double {symbol}[{n}];")
            } else {
                format!("extern const double {symbol};")
            },
            cpp_name: lower,
            cpp_ty: if vector { "Vector".to_owned() } else { "double".to_owned() },
            vector,
            doc,
        });
    }
    let functions = ir.functions.iter().map(|f| function_view(&module, f, n)).collect::<Result<Vec<_>, _>>()?;
    let design: Vec<String> = iface.design.iter().map(|d| d.name.clone()).collect();
    if design.is_empty() {
        return Err("the controller needs the laws' design ports; no function takes them".to_owned());
    }
    let mut fields: Vec<FieldView> = iface
        .design
        .iter()
        .map(|d| {
            let kind = d.kind;
            FieldView {
                name: d.name.clone(),
                rust_ty: rust_array(kind, n),
                c_decl: if kind == Kind::Scalar {
                    format!("double {};", d.name)
                } else {
                    format!("double {}[{}];", d.name, numel(kind, n))
                },
                doc: upper_first(&format!("{}{} ({})", d.doc, unit_text(&d.unit), shape_doc(kind, n))),
                rust_default: format!("arm::DESIGN.{}", d.name),
            }
        })
        .collect();
    let effort = ir.export("EFFORT").ok_or("exports: the controller saturates at EFFORT, which is missing")?;
    fields.push(FieldView {
        name: "effort".to_owned(),
        rust_ty: format!("[f64; {n}]"),
        c_decl: format!("double effort[{n}];"),
        doc: format!(
            "Torque limit of each joint{}, > 0 (INFINITY: none); the update saturates at +-effort ({n} values)",
            unit_text(&effort.unit)
        ),
        rust_default: "arm::EFFORT".to_owned(),
    });
    let mut laws = Vec::new();
    for f in ir.functions.iter().filter(|f| is_law(f, n, &design)) {
        let mut args: Vec<String> = SIGNALS.iter().map(|s| (*s).to_owned()).collect();
        for d in &iface.design {
            args.push(if d.kind == Kind::Scalar { format!("c.{}", d.name) } else { format!("&c.{}", d.name) });
        }
        laws.push(LawView {
            name: f.name.clone(),
            constant: format!("LAW_{}", f.name.to_uppercase()),
            value: i32::try_from(laws.len()).map_err(|e| e.to_string())?,
            summary: summary(&f.doc),
            call: format!("arm::{}({})", f.name, args.join(", ")),
        });
    }
    let default = laws
        .iter()
        .find(|l| l.name == DEFAULT_LAW)
        .or(laws.first())
        .ok_or("the controller needs a law of q, qd, q_ref, qd_ref, qdd_ref and the design; there is none")?;
    let summary = match arm.model {
        ir::Model::Planar => format!("Arm `{module}` ({n} planar links, {} angles).", arm.angles.name()),
        ir::Model::Spatial => format!("Arm `{module}` ({n} joints, from a URDF)."),
    };
    Ok(ArmFfiView {
        type_name: names::camel_case(&module),
        upper: module.to_uppercase(),
        n,
        summary,
        statics,
        functions,
        fields,
        default_law: default.constant.clone(),
        default_law_c: format!("HINFGEN_{}", default.constant),
        laws,
        module,
    })
}

fn template_error(what: &str) -> impl Fn(askama::Error) -> RenderError + '_ {
    move |source| RenderError::Template { what: what.to_owned(), source }
}

/// One arm's FFI module (`ffi/src/<arm>.rs`), formatted.
pub fn render_arm_module(a: &ArmFfiView, regenerate: &str) -> Result<String, RenderError> {
    let banner = banner(MODULE_TEMPLATE, regenerate);
    let what = format!("ffi/src/{}.rs", a.module);
    let src = ModuleTemplate { banner: &banner, a }.render().map_err(template_error(&what))?;
    render::format_rust(&what, &src)
}

/// One arm's block of the C header.
pub fn render_arm_header(a: &ArmFfiView) -> Result<String, RenderError> {
    ArmHeaderTemplate { a }.render().map_err(template_error("hinfgen.h"))
}

/// One arm's class of the C++ header.
pub fn render_arm_cpp(a: &ArmFfiView) -> Result<String, RenderError> {
    ArmCppTemplate { a }.render().map_err(template_error("hinfgen.hpp"))
}

fn banner(template: &str, regenerate: &str) -> Vec<String> {
    crate::render::banner(Some("the IR in `design/ir`"), template, regenerate)
}

/// The FFI view of one arm IR.
pub fn view_of(ir: &Ir) -> Result<ArmFfiView, RenderError> {
    let fail = |message: String| RenderError::Interface { path: ir.path.clone(), message };
    let iface = interface::of(ir).map_err(fail)?;
    arm_view(ir, &iface).map_err(|m| fail(format!("C ABI: {m}")))
}

/// The whole FFI set, as paths relative to `ffi/` → contents: `src/lib.rs`, `src/<arm>.rs`,
/// `include/hinfgen.h`, `include/hinfgen.hpp` and the stamp.
pub fn render_ffi(ir_dir: &Path, regenerate: &str) -> Result<BTreeMap<PathBuf, String>, RenderError> {
    let mut arms = Vec::new();
    for path in render::ir_files(ir_dir)? {
        let ir = ir::load(&path)?;
        arms.push(view_of(&ir)?);
    }
    let mut files = BTreeMap::new();
    // Every arm numbers the same laws the same way (the crate's arms share one interface).
    let laws: Vec<(String, i32, String)> = arms
        .first()
        .map(|a| a.laws.iter().map(|l| (format!("HINFGEN_{}", l.constant), l.value, l.summary.clone())).collect())
        .unwrap_or_default();
    for a in &arms {
        let mine: Vec<(String, i32, String)> =
            a.laws.iter().map(|l| (format!("HINFGEN_{}", l.constant), l.value, l.summary.clone())).collect();
        if mine != laws {
            return Err(RenderError::Interface {
                path: ir_dir.join(format!("{}.json", a.module)),
                message: "C ABI: its controller laws differ from the other arms'".to_owned(),
            });
        }
        files.insert(PathBuf::from(format!("src/{}.rs", a.module)), render_arm_module(a, regenerate)?);
    }
    let common = CommonView {
        statuses: STATUS.iter().map(|(name, v, doc)| (format!("HINFGEN_{name}"), *v, (*doc).to_owned())).collect(),
        laws,
    };
    let lib_banner = banner(LIB_TEMPLATE, regenerate);
    let lib = LibTemplate { banner: &lib_banner, arms: &arms, common: &common }
        .render()
        .map_err(template_error("ffi/src/lib.rs"))?;
    files.insert(PathBuf::from("src/lib.rs"), render::format_rust("ffi/src/lib.rs", &lib)?);
    let blocks = arms.iter().map(render_arm_header).collect::<Result<Vec<_>, _>>()?;
    let header_banner = banner(HEADER_TEMPLATE, regenerate);
    let header = HeaderTemplate { banner: &header_banner, arms: &arms, common: &common, blocks: &blocks }
        .render()
        .map_err(template_error("hinfgen.h"))?;
    files.insert(PathBuf::from("include/hinfgen.h"), tidy(&header));
    let blocks = arms.iter().map(render_arm_cpp).collect::<Result<Vec<_>, _>>()?;
    let cpp_banner = banner(CPP_TEMPLATE, regenerate);
    let cpp = CppTemplate { banner: &cpp_banner, arms: &arms, common: &common, blocks: &blocks }
        .render()
        .map_err(template_error("hinfgen.hpp"))?;
    files.insert(PathBuf::from("include/hinfgen.hpp"), tidy(&cpp));
    files.insert(PathBuf::from(render::STAMP), commit::stamp(&files));
    Ok(files)
}

/// Trailing white space dropped, runs of blank lines cut to one, one final newline.
fn tidy(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut blank = false;
    for line in text.lines().map(str::trim_end) {
        if line.is_empty() {
            if !blank && !out.is_empty() {
                out.push('\n');
            }
            blank = true;
            continue;
        }
        blank = false;
        out.push_str(line);
        out.push('\n');
    }
    out
}
