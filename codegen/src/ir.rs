//! The design IR (design/ir/*.json): serde structs for the raw JSON, and the validated, typed
//! form that the rest of codegen works on.
//!
//! Validation happens here, once, before anything is rendered: shapes, op names, temporaries
//! defined before use and defined once, every output element written exactly once, finite
//! constants. Every failure is an [`IrError`] that names the file, the function and the
//! instruction.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use serde::Deserialize;

/// The IR schema version this codegen understands.
pub const SCHEMA_VERSION: u32 = 5;

/// Everything that can be wrong with an IR file.
#[derive(Debug, thiserror::Error)]
pub enum IrError {
    #[error("{path}: cannot read: {source}")]
    Read { path: PathBuf, source: std::io::Error },
    #[error("{path}: not a valid IR document: {source}")]
    Parse { path: PathBuf, source: serde_json::Error },
    #[error("{path}: {context}: {message}")]
    Invalid { path: PathBuf, context: String, message: String },
}

// ---------------------------------------------------------------------------------------------
// Raw JSON form.

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawIr {
    schema_version: u32,
    generator: Generator,
    source: String,
    input_hash: String,
    arm: Option<ArmInfo>,
    constants: Option<RawConstants>,
    certificate: Option<Certificate>,
    sampling: Option<Sampling>,
    functions: Vec<RawFunction>,
}

/// What running the designed loop needs (design/sampling.py): its fastest closed-loop rate, the
/// longest stable zero-order-hold control period, and the RK4 step that keeps it stable.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sampling {
    /// Largest |eigenvalue| of the linearised error system with the H∞ law, over q [1/s].
    pub fastest_rate: f64,
    /// Where it is attained [rad].
    pub fastest_at: Vec<f64>,
    /// The longest stable zero-order-hold control period [s].
    pub max_period: f64,
    /// The configuration that limits it [rad].
    pub max_period_at: Vec<f64>,
    /// The largest RK4 step that keeps the fastest mode stable [s].
    pub rk4_step: f64,
}

/// The global H∞ certificate computed by design/ (see ../shared/design/hinf.md).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Certificate {
    /// sup_q λ_max(R P₂ᵀ M(q)⁻² P₂ R).
    pub beta_star: f64,
    /// (1/r + 1/β*)^(-1/2).
    pub gamma_star: f64,
    /// √β*.
    pub gamma_ctc_star: f64,
    /// The designed control weight.
    pub r: f64,
    /// The scale applied to the arm file's Q.
    pub q_scale: f64,
    /// How β* was computed.
    pub method: String,
    /// Grid points per free angle, if a grid was used.
    pub resolution: Option<usize>,
    /// Multistart count, if multistart was used.
    pub starts: Option<usize>,
    /// The configuration attaining β* [rad].
    pub maximiser: Vec<f64>,
}

/// Who wrote the IR.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Generator {
    pub name: String,
    pub casadi: String,
}

/// The arm the IR was derived from.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArmInfo {
    /// The arm's name: its arm file's stem and the module name.
    pub name: String,
    /// Number of joints.
    pub n: usize,
    /// How the arm is described and its dynamics derived.
    pub model: Model,
    /// What the joint coordinates q measure.
    pub angles: Angles,
    /// Gravity of the model.
    pub gravity: GravityInfo,
    /// An upper bound on the distance from the first joint to any centre of mass [m].
    pub reach: f64,
    /// Planar arms: the φ with which a link at absolute angle θ points upward by cos(θ + φ)
    /// [rad]; design/ owns the convention and states it as a number.
    #[serde(default)]
    pub angle_offset: Option<f64>,
    /// The runtime physical parameters of the `*_param` functions, with their nominal values.
    pub parameters: Vec<Parameter>,
    /// The joints, in chain order.
    pub joints: Vec<JointInfo>,
    /// URDF arms: where the chain came from (reported, not used by codegen).
    #[serde(default)]
    pub urdf: Option<serde_json::Value>,
}

/// How an arm is described.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Model {
    /// A planar chain of revolute links from an arm file's `[[links]]`.
    Planar,
    /// A spatial serial chain from a URDF.
    Spatial,
}

impl Model {
    /// The IR spelling.
    pub fn name(self) -> &'static str {
        match self {
            Model::Planar => "planar",
            Model::Spatial => "spatial",
        }
    }

    /// The generated crate's parameter struct for arms of this model.
    pub fn params_type(self) -> &'static str {
        match self {
            Model::Planar => "PlanarParams",
            Model::Spatial => "SpatialParams",
        }
    }
}

/// What the joint coordinates q measure.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Angles {
    /// Absolute link angles.
    Absolute,
    /// Joint angles relative to the previous link.
    Relative,
}

impl Angles {
    /// The arm-file spelling.
    pub fn name(self) -> &'static str {
        match self {
            Angles::Absolute => "absolute",
            Angles::Relative => "relative",
        }
    }
}

/// The direction a link at absolute angle zero points to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Reference {
    /// Against gravity.
    Up,
    /// Along gravity.
    Down,
    /// Perpendicular to gravity.
    Horizontal,
}

impl Reference {
    /// The arm-file spelling.
    pub fn name(self) -> &'static str {
        match self {
            Reference::Up => "up",
            Reference::Down => "down",
            Reference::Horizontal => "horizontal",
        }
    }
}

/// Gravity of the arm's model.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GravityInfo {
    /// Magnitude [m/s^2].
    pub magnitude: f64,
    /// Planar arms: the direction of angle zero.
    #[serde(default)]
    pub reference: Option<Reference>,
    /// URDF arms: the gravity vector in the base frame [m/s^2].
    #[serde(default)]
    pub vector: Option<[f64; 3]>,
}

/// One runtime physical parameter (`size` values per link) of the `*_param` functions.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Parameter {
    /// The port name the `*_param` functions take it by.
    pub name: String,
    /// Values per link: 1 (a number per link) or more (a vector per link).
    pub size: usize,
    /// Its unit.
    pub unit: String,
    /// What it is.
    pub doc: String,
    /// The nominal values, one row of `size` per link.
    pub nominal: Vec<Vec<f64>>,
}

/// One joint.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointInfo {
    /// Its name (the URDF's, or `joint<k>` for planar arms).
    pub name: String,
    /// `revolute` or `prismatic`.
    pub kind: String,
    /// Torque (or force) limit [N m or N]; `None` (null in the IR): unlimited.
    pub effort: Option<f64>,
    /// Position limits [rad or m]; `None`: unlimited.
    #[serde(default)]
    pub lower: Option<f64>,
    /// See `lower`.
    #[serde(default)]
    pub upper: Option<f64>,
    /// Velocity limit; `None`: unlimited.
    #[serde(default)]
    pub velocity: Option<f64>,
    /// Viscous friction coefficient of the URDF's `<dynamics damping>`.
    #[serde(default)]
    pub damping: Option<f64>,
    /// Coulomb friction of the URDF's `<dynamics friction>`.
    #[serde(default)]
    pub friction: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawConstants {
    kp: Vec<Vec<f64>>,
    kv: Vec<Vec<f64>>,
    q: Vec<Vec<f64>>,
    w: Vec<Vec<f64>>,
    r: f64,
    p: Vec<Vec<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFunction {
    name: String,
    doc: String,
    inputs: Vec<Port>,
    outputs: Vec<Port>,
    benchmark: bool,
    op_count: usize,
    op_counts: BTreeMap<String, usize>,
    #[serde(default)]
    alternatives: BTreeMap<String, usize>,
    instructions: Vec<RawInstruction>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawInstruction {
    op: String,
    out: Option<usize>,
    args: Option<Vec<usize>>,
    input: Option<usize>,
    output: Option<usize>,
    nz: Option<usize>,
    arg: Option<usize>,
    value: Option<f64>,
}

// ---------------------------------------------------------------------------------------------
// Validated form.

/// A named function input or output: a dense matrix of `shape[0]` rows and `shape[1]` columns,
/// stored column-major in the IR.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Port {
    pub name: String,
    pub shape: [usize; 2],
    pub unit: String,
    pub doc: String,
}

impl Port {
    /// Number of elements.
    pub fn numel(&self) -> usize {
        self.shape[0] * self.shape[1]
    }
}

/// Operations with one argument.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum UnaryOp {
    Neg,
    Sq,
    Twice,
    Inv,
    Sqrt,
    Sin,
    Cos,
    Tan,
    Asin,
    Acos,
    Atan,
    Exp,
    Log,
    Abs,
    Sinh,
    Cosh,
    Tanh,
    Copy,
}

/// Operations with two arguments.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum BinaryOp {
    Add,
    Sub,
    Mul,
    Div,
    Pow,
    Atan2,
    Min,
    Max,
}

impl UnaryOp {
    /// Every unary op, in IR-name order of declaration.
    pub const ALL: [UnaryOp; 18] = [
        UnaryOp::Neg,
        UnaryOp::Sq,
        UnaryOp::Twice,
        UnaryOp::Inv,
        UnaryOp::Sqrt,
        UnaryOp::Sin,
        UnaryOp::Cos,
        UnaryOp::Tan,
        UnaryOp::Asin,
        UnaryOp::Acos,
        UnaryOp::Atan,
        UnaryOp::Exp,
        UnaryOp::Log,
        UnaryOp::Abs,
        UnaryOp::Sinh,
        UnaryOp::Cosh,
        UnaryOp::Tanh,
        UnaryOp::Copy,
    ];

    /// The stable IR name.
    pub fn name(self) -> &'static str {
        match self {
            UnaryOp::Neg => "neg",
            UnaryOp::Sq => "sq",
            UnaryOp::Twice => "twice",
            UnaryOp::Inv => "inv",
            UnaryOp::Sqrt => "sqrt",
            UnaryOp::Sin => "sin",
            UnaryOp::Cos => "cos",
            UnaryOp::Tan => "tan",
            UnaryOp::Asin => "asin",
            UnaryOp::Acos => "acos",
            UnaryOp::Atan => "atan",
            UnaryOp::Exp => "exp",
            UnaryOp::Log => "log",
            UnaryOp::Abs => "abs",
            UnaryOp::Sinh => "sinh",
            UnaryOp::Cosh => "cosh",
            UnaryOp::Tanh => "tanh",
            UnaryOp::Copy => "copy",
        }
    }
}

impl BinaryOp {
    /// Every binary op.
    pub const ALL: [BinaryOp; 8] = [
        BinaryOp::Add,
        BinaryOp::Sub,
        BinaryOp::Mul,
        BinaryOp::Div,
        BinaryOp::Pow,
        BinaryOp::Atan2,
        BinaryOp::Min,
        BinaryOp::Max,
    ];

    /// The stable IR name.
    pub fn name(self) -> &'static str {
        match self {
            BinaryOp::Add => "add",
            BinaryOp::Sub => "sub",
            BinaryOp::Mul => "mul",
            BinaryOp::Div => "div",
            BinaryOp::Pow => "pow",
            BinaryOp::Atan2 => "atan2",
            BinaryOp::Min => "min",
            BinaryOp::Max => "max",
        }
    }
}

/// One SSA instruction. Temporaries are numbered; each is defined exactly once.
#[derive(Debug, Clone, PartialEq)]
pub enum Instr {
    /// `out = inputs[input][nz]` (column-major element index).
    Input {
        input: usize,
        nz: usize,
        out: usize,
    },
    /// `outputs[output][nz] = arg`.
    Output {
        output: usize,
        nz: usize,
        arg: usize,
    },
    /// `out = value`.
    Const {
        value: f64,
        out: usize,
    },
    Unary {
        op: UnaryOp,
        arg: usize,
        out: usize,
    },
    Binary {
        op: BinaryOp,
        lhs: usize,
        rhs: usize,
        out: usize,
    },
}

/// A validated straight-line function.
#[derive(Debug, Clone)]
pub struct Function {
    pub name: String,
    pub doc: String,
    pub inputs: Vec<Port>,
    pub outputs: Vec<Port>,
    /// Whether the benchmarks time it (design/functions.py `BENCHMARKED`).
    pub benchmark: bool,
    /// Arithmetic operations by IR name.
    pub op_counts: BTreeMap<String, usize>,
    /// When design/ measured several derivations and shipped the cheapest: each one's op count.
    pub alternatives: BTreeMap<String, usize>,
    pub instructions: Vec<Instr>,
}

impl Function {
    /// Total arithmetic operations.
    pub fn op_count(&self) -> usize {
        self.op_counts.values().sum()
    }
}

/// Controller constants of an arm.
#[derive(Debug, Clone)]
pub struct Constants {
    pub kp: Vec<Vec<f64>>,
    pub kv: Vec<Vec<f64>>,
    pub q: Vec<Vec<f64>>,
    pub w: Vec<Vec<f64>>,
    pub r: f64,
    pub p: Vec<Vec<f64>>,
}

/// A validated IR document.
#[derive(Debug, Clone)]
pub struct Ir {
    /// Where it was read from, as given.
    pub path: PathBuf,
    pub generator: Generator,
    /// The arm file the IR was derived from.
    pub source: String,
    pub input_hash: String,
    /// Present for arm IR; absent for fixtures such as the printer-coverage one.
    pub arm: Option<ArmInfo>,
    pub constants: Option<Constants>,
    pub certificate: Option<Certificate>,
    /// What running the designed loop needs; present exactly for arm IR.
    pub sampling: Option<Sampling>,
    pub functions: Vec<Function>,
}

impl Ir {
    /// The module name: the arm's name, or the file stem for fixtures.
    pub fn module_name(&self) -> String {
        match &self.arm {
            Some(arm) => arm.name.clone(),
            None => self.path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default(),
        }
    }

    /// The function called `name`, if any.
    pub fn function(&self, name: &str) -> Option<&Function> {
        self.functions.iter().find(|f| f.name == name)
    }
}

/// Read and validate one IR file.
pub fn load(path: &Path) -> Result<Ir, IrError> {
    let text = std::fs::read_to_string(path).map_err(|source| IrError::Read { path: path.to_owned(), source })?;
    parse(&text, path)
}

/// Parse and validate IR text; `path` is used in messages only.
pub fn parse(text: &str, path: &Path) -> Result<Ir, IrError> {
    let raw: RawIr = serde_json::from_str(text).map_err(|source| IrError::Parse { path: path.to_owned(), source })?;
    let v = Validator { path };
    v.ir(raw)
}

const RUST_KEYWORDS: &[&str] = &[
    "as", "async", "await", "break", "const", "continue", "crate", "dyn", "else", "enum", "extern", "false", "fn",
    "for", "gen", "if", "impl", "in", "let", "loop", "match", "mod", "move", "mut", "pub", "ref", "return", "self",
    "static", "struct", "super", "trait", "true", "type", "unsafe", "use", "where", "while", "abstract", "become",
    "box", "do", "final", "macro", "override", "priv", "try", "typeof", "unsized", "virtual", "yield",
];

/// Module names an arm may not take: the generated crate's own modules and files, and the crates
/// its code names by path (design/config.py refuses them first, before any IR is written).
pub const RESERVED_MODULES: &[&str] = &["lib", "flat", "core", "std", "alloc", "libm"];

/// The generated crate's own type names, which an arm's CamelCase type may not take.
pub const RESERVED_TYPES: &[&str] = &["Arm", "ParamSet", "PlanarParams", "SpatialParams", "Function"];

struct Validator<'a> {
    path: &'a Path,
}

impl Validator<'_> {
    fn err(&self, context: impl Into<String>, message: impl Into<String>) -> IrError {
        IrError::Invalid { path: self.path.to_owned(), context: context.into(), message: message.into() }
    }

    fn identifier(&self, context: &str, name: &str) -> Result<(), IrError> {
        let mut chars = name.chars();
        let ok_start = chars.next().is_some_and(|c| c.is_ascii_lowercase());
        let ok_rest = chars.all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_');
        if !ok_start || !ok_rest {
            return Err(self.err(context, format!("{name:?} must be a lower-case identifier matching [a-z][a-z0-9_]*")));
        }
        if RUST_KEYWORDS.contains(&name) {
            return Err(self.err(context, format!("{name:?} is a Rust keyword")));
        }
        Ok(())
    }

    fn ir(&self, raw: RawIr) -> Result<Ir, IrError> {
        if raw.schema_version != SCHEMA_VERSION {
            return Err(self.err(
                "schema_version",
                format!(
                    "this codegen reads schema version {SCHEMA_VERSION}, the file has {}; regenerate the IR with `make design`",
                    raw.schema_version
                ),
            ));
        }
        if raw.input_hash.len() != 64 || !raw.input_hash.chars().all(|c| c.is_ascii_hexdigit()) {
            return Err(self.err("input_hash", "must be 64 hexadecimal digits (SHA-256)"));
        }
        if let Some(arm) = &raw.arm {
            self.arm(arm)?;
        }
        let constants = match (raw.constants, &raw.arm) {
            (Some(c), Some(arm)) => Some(self.constants(c, arm.n)?),
            (None, None) => None,
            _ => return Err(self.err("constants", "present exactly when `arm` is present")),
        };
        let certificate = match (raw.certificate, &raw.arm) {
            (Some(c), Some(arm)) => Some(self.certificate(c, arm.n)?),
            (None, None) => None,
            _ => return Err(self.err("certificate", "present exactly when `arm` is present")),
        };
        let sampling = match (raw.sampling, &raw.arm) {
            (Some(s), Some(arm)) => Some(self.sampling(s, arm.n)?),
            (None, None) => None,
            _ => return Err(self.err("sampling", "present exactly when `arm` is present")),
        };
        let mut names = BTreeSet::new();
        let mut functions = Vec::with_capacity(raw.functions.len());
        for (i, f) in raw.functions.into_iter().enumerate() {
            let context = format!("functions[{i}] ({})", f.name);
            self.identifier(&context, &f.name)?;
            if !names.insert(f.name.clone()) {
                return Err(self.err(context, "duplicate function name"));
            }
            functions.push(self.function(&context, f)?);
        }
        Ok(Ir {
            path: self.path.to_owned(),
            generator: raw.generator,
            source: raw.source,
            input_hash: raw.input_hash,
            arm: raw.arm,
            constants,
            certificate,
            sampling,
            functions,
        })
    }

    fn sampling(&self, s: Sampling, n: usize) -> Result<Sampling, IrError> {
        for (name, x) in [("fastest_rate", s.fastest_rate), ("max_period", s.max_period), ("rk4_step", s.rk4_step)] {
            if !(x.is_finite() && x > 0.0) {
                return Err(self.err(format!("sampling.{name}"), format!("must be finite and > 0, got {x}")));
            }
        }
        for (name, q) in [("fastest_at", &s.fastest_at), ("max_period_at", &s.max_period_at)] {
            if q.len() != n || q.iter().any(|x| !x.is_finite()) {
                return Err(self.err(format!("sampling.{name}"), format!("must be {n} finite angles")));
            }
        }
        Ok(s)
    }

    fn certificate(&self, c: Certificate, n: usize) -> Result<Certificate, IrError> {
        let positive = |name: &str, x: f64| {
            if x.is_finite() && x > 0.0 {
                Ok(())
            } else {
                Err(self.err(format!("certificate.{name}"), format!("must be finite and > 0, got {x}")))
            }
        };
        positive("beta_star", c.beta_star)?;
        positive("gamma_star", c.gamma_star)?;
        positive("gamma_ctc_star", c.gamma_ctc_star)?;
        positive("r", c.r)?;
        positive("q_scale", c.q_scale)?;
        // γ* must be what the formula gives: the generated doc comments quote it as certified.
        let expect = (1.0 / c.r + 1.0 / c.beta_star).powf(-0.5);
        if (c.gamma_star - expect).abs() > 1e-12 * expect
            || (c.gamma_ctc_star - c.beta_star.sqrt()).abs() > 1e-12 * c.gamma_ctc_star
        {
            return Err(self.err("certificate", "gamma_star / gamma_ctc_star do not follow from beta_star and r"));
        }
        if c.maximiser.len() != n || c.maximiser.iter().any(|x| !x.is_finite()) {
            return Err(self.err("certificate.maximiser", format!("must be {n} finite angles")));
        }
        Ok(c)
    }

    fn arm(&self, arm: &ArmInfo) -> Result<(), IrError> {
        self.identifier("arm.name", &arm.name)?;
        if RESERVED_MODULES.contains(&arm.name.as_str()) {
            return Err(self.err(
                "arm.name",
                format!("{:?} is reserved by the generated crate ({})", arm.name, RESERVED_MODULES.join(", ")),
            ));
        }
        let type_name = crate::view::camel_case(&arm.name);
        if RESERVED_TYPES.contains(&type_name.as_str()) {
            return Err(self.err(
                "arm.name",
                format!("{:?} becomes the type {type_name}, which the generated crate uses", arm.name),
            ));
        }
        if arm.n == 0 || arm.joints.len() != arm.n {
            return Err(self.err(
                "arm.joints",
                format!("n = {} but {} joints are listed; need n >= 1 joints", arm.n, arm.joints.len()),
            ));
        }
        for (i, joint) in arm.joints.iter().enumerate() {
            if !joint.effort.is_none_or(|e| e.is_finite() && e > 0.0) {
                return Err(self.err(format!("arm.joints[{i}].effort"), "must be finite and > 0, or null"));
            }
            if !matches!(joint.kind.as_str(), "revolute" | "prismatic") {
                return Err(self.err(format!("arm.joints[{i}].kind"), "must be \"revolute\" or \"prismatic\""));
            }
        }
        if !(arm.gravity.magnitude.is_finite() && arm.gravity.magnitude >= 0.0) {
            return Err(self.err("arm.gravity.magnitude", "must be finite and >= 0"));
        }
        if !(arm.reach.is_finite() && arm.reach >= 0.0) {
            return Err(self.err("arm.reach", "must be finite and >= 0"));
        }
        match (arm.model, arm.angle_offset, arm.gravity.reference) {
            (Model::Planar, Some(offset), Some(_)) if offset.is_finite() => {}
            (Model::Planar, ..) => {
                return Err(
                    self.err("arm.angle_offset", "a planar arm needs a finite angle_offset and gravity.reference")
                );
            }
            (Model::Spatial, None, None) => {}
            (Model::Spatial, ..) => {
                return Err(self.err("arm.angle_offset", "only planar arms have angle_offset and gravity.reference"));
            }
        }
        let mut names = BTreeSet::new();
        for (i, p) in arm.parameters.iter().enumerate() {
            let ctx = format!("arm.parameters[{i}]");
            self.identifier(&ctx, &p.name)?;
            if !names.insert(&p.name) {
                return Err(self.err(ctx, format!("parameter {:?} is listed twice", p.name)));
            }
            let ok = p.size >= 1
                && p.nominal.len() == arm.n
                && p.nominal.iter().all(|row| row.len() == p.size && row.iter().all(|x| x.is_finite()));
            if !ok {
                return Err(self.err(
                    ctx,
                    format!("nominal must be {} rows (one per link) of size = {} finite values", arm.n, p.size),
                ));
            }
        }
        Ok(())
    }

    fn matrix(&self, name: &str, m: Vec<Vec<f64>>, dim: usize) -> Result<Vec<Vec<f64>>, IrError> {
        let context = format!("constants.{name}");
        if m.len() != dim || m.iter().any(|row| row.len() != dim) {
            return Err(self.err(context, format!("must be {dim}x{dim}")));
        }
        if m.iter().flatten().any(|x| !x.is_finite()) {
            return Err(self.err(context, "must be finite"));
        }
        Ok(m)
    }

    fn constants(&self, c: RawConstants, n: usize) -> Result<Constants, IrError> {
        if !(c.r.is_finite() && c.r > 0.0) {
            return Err(self.err("constants.r", format!("must be finite and > 0, got {}", c.r)));
        }
        Ok(Constants {
            kp: self.matrix("kp", c.kp, n)?,
            kv: self.matrix("kv", c.kv, n)?,
            q: self.matrix("q", c.q, 2 * n)?,
            w: self.matrix("w", c.w, 2 * n)?,
            r: c.r,
            p: self.matrix("p", c.p, 2 * n)?,
        })
    }

    /// Inputs and outputs share one namespace in the generated function, so names must be
    /// unique across both.
    fn ports(&self, context: &str, inputs: &[Port], outputs: &[Port]) -> Result<(), IrError> {
        let mut seen: BTreeMap<&str, String> = BTreeMap::new();
        let all = inputs.iter().map(|p| ("inputs", p)).chain(outputs.iter().map(|p| ("outputs", p)));
        let mut index: BTreeMap<&str, usize> = BTreeMap::new();
        for (kind, port) in all {
            let i = index.entry(kind).or_default();
            let ctx = format!("{context}: {kind}[{i}]");
            *i += 1;
            self.identifier(&ctx, &port.name)?;
            if let Some(first) = seen.insert(&port.name, ctx.clone()) {
                return Err(self.err(ctx, format!("name {:?} is already used by {first}", port.name)));
            }
            if port.shape[0] == 0 || port.shape[1] == 0 {
                return Err(self.err(ctx, format!("shape {:?} has a zero dimension", port.shape)));
            }
        }
        Ok(())
    }

    fn function(&self, context: &str, f: RawFunction) -> Result<Function, IrError> {
        self.ports(context, &f.inputs, &f.outputs)?;
        if f.outputs.is_empty() {
            return Err(self.err(context, "a function needs at least one output"));
        }
        let mut defined: BTreeSet<usize> = BTreeSet::new();
        let mut written: Vec<Vec<bool>> = f.outputs.iter().map(|p| vec![false; p.numel()]).collect();
        let mut counts: BTreeMap<String, usize> = BTreeMap::new();
        let mut instructions = Vec::with_capacity(f.instructions.len());
        for (k, raw) in f.instructions.into_iter().enumerate() {
            let ctx = format!("{context}: instructions[{k}] ({})", raw.op);
            let instr = self.instruction(&ctx, &raw, &f.inputs, &f.outputs)?;
            let (reads, defines): (Vec<usize>, Option<usize>) = match &instr {
                Instr::Input { out, .. } | Instr::Const { out, .. } => (vec![], Some(*out)),
                Instr::Output { arg, .. } => (vec![*arg], None),
                Instr::Unary { arg, out, .. } => (vec![*arg], Some(*out)),
                Instr::Binary { lhs, rhs, out, .. } => (vec![*lhs, *rhs], Some(*out)),
            };
            for t in reads {
                if !defined.contains(&t) {
                    return Err(self.err(ctx, format!("temporary {t} is used before it is defined")));
                }
            }
            if let Some(t) = defines
                && !defined.insert(t)
            {
                return Err(self.err(ctx, format!("temporary {t} is defined twice (the IR must be SSA)")));
            }
            if let Instr::Output { output, nz, .. } = instr {
                let slot = &mut written[output][nz];
                if *slot {
                    return Err(
                        self.err(ctx, format!("output {:?} element {nz} is written twice", f.outputs[output].name))
                    );
                }
                *slot = true;
            }
            match instr {
                Instr::Unary { op, .. } if op != UnaryOp::Copy => *counts.entry(op.name().to_owned()).or_default() += 1,
                Instr::Binary { op, .. } => *counts.entry(op.name().to_owned()).or_default() += 1,
                _ => {}
            }
            instructions.push(instr);
        }
        for (port, w) in f.outputs.iter().zip(&written) {
            if let Some(nz) = w.iter().position(|x| !x) {
                return Err(self.err(context, format!("output {:?} element {nz} is never written", port.name)));
            }
        }
        let total: usize = counts.values().sum();
        if counts != f.op_counts || total != f.op_count {
            return Err(self.err(
                context,
                format!(
                    "op_count {} / op_counts {:?} do not match the instructions ({total} / {counts:?})",
                    f.op_count, f.op_counts
                ),
            ));
        }
        Ok(Function {
            name: f.name,
            doc: f.doc,
            inputs: f.inputs,
            outputs: f.outputs,
            benchmark: f.benchmark,
            op_counts: counts,
            alternatives: f.alternatives,
            instructions,
        })
    }

    fn instruction(
        &self,
        ctx: &str,
        raw: &RawInstruction,
        inputs: &[Port],
        outputs: &[Port],
    ) -> Result<Instr, IrError> {
        let need =
            |field: Option<usize>, name: &str| field.ok_or_else(|| self.err(ctx, format!("missing field `{name}`")));
        let args = |count: usize| -> Result<&[usize], IrError> {
            match &raw.args {
                Some(a) if a.len() == count => Ok(a.as_slice()),
                Some(a) => Err(self.err(ctx, format!("needs {count} args, has {}", a.len()))),
                None => Err(self.err(ctx, "missing field `args`")),
            }
        };
        let element =
            |index: usize, nz: usize, ports: &[Port], kind: &str| match ports.get(index) {
                None => Err(self.err(ctx, format!("{kind} {index} does not exist ({} {kind}s)", ports.len()))),
                Some(p) if nz >= p.numel() => Err(self
                    .err(ctx, format!("element {nz} is out of range for {kind} {:?} of shape {:?}", p.name, p.shape))),
                Some(_) => Ok(()),
            };
        let op = raw.op.as_str();
        if op == "input" {
            let (input, nz) = (need(raw.input, "input")?, need(raw.nz, "nz")?);
            element(input, nz, inputs, "input")?;
            return Ok(Instr::Input { input, nz, out: need(raw.out, "out")? });
        }
        if op == "output" {
            let (output, nz) = (need(raw.output, "output")?, need(raw.nz, "nz")?);
            element(output, nz, outputs, "output")?;
            return Ok(Instr::Output { output, nz, arg: need(raw.arg, "arg")? });
        }
        if op == "const" {
            let value = raw.value.ok_or_else(|| self.err(ctx, "missing field `value`"))?;
            if !value.is_finite() {
                return Err(self.err(ctx, format!("constant {value} is not finite")));
            }
            return Ok(Instr::Const { value, out: need(raw.out, "out")? });
        }
        if let Some(u) = UnaryOp::ALL.iter().find(|u| u.name() == op) {
            let a = args(1)?;
            return Ok(Instr::Unary { op: *u, arg: a[0], out: need(raw.out, "out")? });
        }
        if let Some(b) = BinaryOp::ALL.iter().find(|b| b.name() == op) {
            let a = args(2)?;
            return Ok(Instr::Binary { op: *b, lhs: a[0], rhs: a[1], out: need(raw.out, "out")? });
        }
        let known: Vec<&str> = ["input", "output", "const"]
            .into_iter()
            .chain(UnaryOp::ALL.iter().map(|u| u.name()))
            .chain(BinaryOp::ALL.iter().map(|b| b.name()))
            .collect();
        Err(self.err(ctx, format!("unknown op {op:?}; known ops are {}", known.join(", "))))
    }
}
