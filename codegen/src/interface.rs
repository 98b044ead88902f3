//! The `Arm` trait, read off the IR: every arm's functions, with their ports, and the constants
//! design/ marks as trait items form one generic interface. design/functions.py is the only place
//! that lists the functions and design/ir.py the one that lists the constants; this module turns
//! those lists into the trait, each arm's impl and its table of functions callable by name, and
//! checks that every arm of a crate provides the same interface.

use crate::ir::{ElementType, Function, Ir, Model, Port};

/// How a port appears in the generic trait.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// `[f64; N]`
    Vector,
    /// `[[f64; N]; N]`, row-major.
    Matrix,
    /// `f64`
    Scalar,
    /// `[[f64; K]; N]`: K values per joint (a runtime parameter such as a centre of mass).
    Rows(usize),
}

impl Kind {
    /// The kind of a port of shape `shape` in an arm with `n` joints, if the trait can express it.
    pub fn of(shape: [usize; 2], n: usize) -> Option<Kind> {
        match shape {
            [1, 1] => Some(Kind::Scalar),
            [r, 1] if r == n => Some(Kind::Vector),
            [r, c] if r == n && c == n => Some(Kind::Matrix),
            [r, c] if r == n => Some(Kind::Rows(c)),
            _ => None,
        }
    }
}

/// One argument of a trait method.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Arg {
    /// An IR input passed through.
    Port { name: String, kind: Kind },
    /// All runtime physical parameters, as one `&Self::Params`.
    Params,
    /// The controller design's ports (design/facts.toml) and their kinds, as one `&Design<N>`.
    Design(Vec<(String, Kind)>),
}

/// One trait method: an IR function in generic form.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Method {
    /// The function name.
    pub name: String,
    /// Its one-line doc.
    pub doc: String,
    /// Arguments in order.
    pub args: Vec<Arg>,
    /// Output kinds in order (one output gives a plain return type, several a tuple).
    pub outputs: Vec<Kind>,
}

/// One runtime parameter: a field of the model's parameter struct.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Param {
    pub name: String,
    /// Values per link.
    pub size: usize,
    pub unit: String,
    pub doc: String,
}

/// One field of the controller design struct: a design port of the laws.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DesignField {
    pub name: String,
    /// n x n matrix or scalar.
    pub kind: Kind,
    pub unit: String,
    pub doc: String,
}

/// One constant of the trait: an IR export that design/ marked as a trait item.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TraitConst {
    pub name: String,
    pub ty: ElementType,
    /// Scalar, n-vector or n x n matrix (the validator allows no other shape).
    pub kind: Kind,
    /// The trait's doc of it.
    pub doc: String,
}

/// The constants the trait's own code reads: `gamma_star_at` reads the trait item `BETA_STAR`,
/// each impl's `weighted_error_sq` the module constant `W`.
const TRAIT_NEEDS: &str = "BETA_STAR";
const IMPL_NEEDS: &str = "W";
/// The runtime parameter `ParamSet::total_mass` sums.
const MASS: &str = "mass";

/// The interface of one arm IR: the constants, the methods and the runtime parameters.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Interface {
    /// The arm's model, which names its parameter struct.
    pub model: Model,
    /// The trait's constants, in IR order.
    pub consts: Vec<TraitConst>,
    /// The parameters, as the fields of the model's parameter struct.
    pub params: Vec<Param>,
    /// One method per IR function, in IR order.
    pub methods: Vec<Method>,
    /// The controller design's fields, as the laws take them (empty if no function does).
    pub design: Vec<DesignField>,
}

fn port_kind(f: &Function, p: &Port, n: usize) -> Result<Kind, String> {
    Kind::of(p.shape, n).ok_or_else(|| {
        format!(
            "function {}: port {} has shape {:?}; the Arm trait expresses n-vectors, n x n matrices and scalars (n = {n})",
            f.name, p.name, p.shape
        )
    })
}

fn method(f: &Function, params: &[Param], n: usize) -> Result<Method, String> {
    let param_names: Vec<&str> = params.iter().map(|p| p.name.as_str()).collect();
    let first_param = f.inputs.iter().position(|p| param_names.contains(&p.name.as_str()));
    let (plain, given) = f.inputs.split_at(first_param.unwrap_or(f.inputs.len()));
    if !given.is_empty() {
        let got: Vec<&str> = given.iter().map(|p| p.name.as_str()).collect();
        if got != param_names {
            return Err(format!(
                "function {}: physical parameters must come last and all in the order {param_names:?}, got {got:?}",
                f.name
            ));
        }
        for (port, param) in given.iter().zip(params) {
            if port.shape != [n, param.size] {
                return Err(format!(
                    "function {}: parameter {} must have shape [{n}, {}] (one row per link), got {:?}",
                    f.name, port.name, param.size, port.shape
                ));
            }
        }
    }
    // The controller design's ports: all of them, in the facts' order, right after the signals.
    let design = &crate::names::facts().design.ports;
    let first_design = plain.iter().position(|p| design.contains(&p.name));
    let (plain, design_given) = plain.split_at(first_design.unwrap_or(plain.len()));
    if !design_given.is_empty() {
        let got: Vec<&str> = design_given.iter().map(|p| p.name.as_str()).collect();
        if got != *design {
            return Err(format!(
                "function {}: the design's ports must come after the signals, all and in the order {design:?}, got {got:?}",
                f.name
            ));
        }
    }
    let mut fields = Vec::with_capacity(design_given.len());
    for p in design_given {
        let kind = port_kind(f, p, n)?;
        if !matches!(kind, Kind::Matrix | Kind::Scalar) {
            return Err(format!(
                "function {}: design port {} must be n x n or a scalar, got {:?}",
                f.name, p.name, p.shape
            ));
        }
        fields.push((p.name.clone(), kind));
    }
    let mut args = Vec::with_capacity(plain.len() + 2);
    for p in plain {
        args.push(Arg::Port { name: p.name.clone(), kind: port_kind(f, p, n)? });
    }
    if !fields.is_empty() {
        args.push(Arg::Design(fields));
    }
    if !given.is_empty() {
        args.push(Arg::Params);
    }
    let outputs = f.outputs.iter().map(|p| port_kind(f, p, n)).collect::<Result<_, _>>()?;
    let doc = f.doc.split(". ").next().unwrap_or_default().trim_end_matches('.').to_owned() + ".";
    Ok(Method { name: f.name.clone(), doc, args, outputs })
}

/// The interface an arm IR provides.
pub fn of(ir: &Ir) -> Result<Interface, String> {
    let arm = ir.arm.as_ref().ok_or("has no `arm` section; only arm IR has an Arm interface")?;
    let params: Vec<Param> = arm
        .parameters
        .iter()
        .map(|p| Param { name: p.name.clone(), size: p.size, unit: p.unit.clone(), doc: p.doc.clone() })
        .collect();
    let methods: Vec<Method> = ir.functions.iter().map(|f| method(f, &params, arm.n)).collect::<Result<_, _>>()?;
    let consts: Vec<TraitConst> = ir
        .exports
        .iter()
        .filter_map(|e| {
            let kind = match e.shape.len() {
                0 => Kind::Scalar,
                1 => Kind::Vector,
                _ => Kind::Matrix,
            };
            e.trait_doc.as_ref().map(|doc| TraitConst { name: e.name.clone(), ty: e.ty, kind, doc: doc.clone() })
        })
        .collect();
    if !consts.iter().any(|c| c.name == TRAIT_NEEDS && c.ty == ElementType::F64 && c.kind == Kind::Scalar) {
        return Err(format!("exports: the Arm trait needs the f64 item {TRAIT_NEEDS} (gamma_star_at reads it)"));
    }
    let w_shape = vec![2 * arm.n, 2 * arm.n];
    if !ir.export(IMPL_NEEDS).is_some_and(|w| w.ty == ElementType::F64 && w.shape == w_shape) {
        return Err(format!(
            "exports: the Arm impl needs the 2n x 2n f64 constant {IMPL_NEEDS} (weighted_error_sq reads it)"
        ));
    }
    if !params.iter().any(|p| p.name == MASS && p.size == 1) {
        return Err(format!("arm.parameters: ParamSet::total_mass needs a parameter {MASS:?} of size 1"));
    }
    for p in &params {
        let name = p.name.to_uppercase();
        let shape = if p.size == 1 { vec![arm.n] } else { vec![arm.n, p.size] };
        if !ir.export(&name).is_some_and(|e| e.ty == ElementType::F64 && e.shape == shape) {
            return Err(format!(
                "exports: NOMINAL needs the f64 constant {name} of shape {shape:?} (parameter {})",
                p.name
            ));
        }
    }
    // The design struct's fields: the design ports of the first function that takes them (every
    // law takes all of them, checked above), each with its designed value as a constant.
    let mut design = Vec::new();
    for (f, m) in ir.functions.iter().zip(&methods) {
        let Some(Arg::Design(fields)) = m.args.iter().find(|a| matches!(a, Arg::Design(_))) else { continue };
        let fields: Vec<DesignField> = fields
            .iter()
            .map(|(name, kind)| {
                let port = f.inputs.iter().find(|p| &p.name == name).expect("a design field is a port");
                DesignField { name: name.clone(), kind: *kind, unit: port.unit.clone(), doc: port.doc.clone() }
            })
            .collect();
        if design.is_empty() {
            design = fields;
        } else if design != fields {
            return Err(format!("function {}: its design ports differ from the other laws'", f.name));
        }
    }
    for d in &design {
        let name = d.name.to_uppercase();
        let shape = if d.kind == Kind::Scalar { vec![] } else { vec![arm.n, arm.n] };
        if !ir.export(&name).is_some_and(|e| e.ty == ElementType::F64 && e.shape == shape) {
            return Err(format!(
                "exports: DESIGN needs the f64 constant {name} of shape {shape:?} (design port {})",
                d.name
            ));
        }
    }
    Ok(Interface { model: arm.model, consts, params, methods, design })
}

/// Check that `other` provides exactly the interface `first` does (names, arguments, outputs).
/// Runtime parameters must agree between arms of one model, which share a parameter struct.
pub fn same(first: &Interface, other: &Interface) -> Result<(), String> {
    if first.model == other.model && first.params != other.params {
        return Err(format!("its runtime parameters differ from the other {} arms'", other.model.name()));
    }
    if first.consts != other.consts {
        let names = |i: &Interface| i.consts.iter().map(|c| c.name.clone()).collect::<Vec<_>>();
        return Err(format!(
            "its Arm constants {:?} (names, types or trait docs) differ from the other arms' {:?}",
            names(other),
            names(first)
        ));
    }
    if first.design != other.design {
        return Err("its controller design's ports differ from the other arms'".to_owned());
    }
    let names = |i: &Interface| i.methods.iter().map(|m| m.name.clone()).collect::<Vec<_>>();
    if names(first) != names(other) {
        return Err(format!("its functions {:?} differ from the other arms' {:?}", names(other), names(first)));
    }
    for (a, b) in first.methods.iter().zip(&other.methods) {
        if (&a.args, &a.outputs) != (&b.args, &b.outputs) {
            return Err(format!("function {} has other arguments or outputs than in the other arms", a.name));
        }
    }
    Ok(())
}
