//! The typed sections of an IR document: the arm, its certificate and sampling, and the
//! validated functions. Sections with no rule beyond their types are deserialized directly.

use std::collections::BTreeMap;
use std::path::PathBuf;

use serde::Deserialize;

use super::ops::Instr;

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

/// The global H∞ certificate computed by design/ (derived in docs/hinf.md, after "Tracking
/// control of robots using Global H∞ robust control").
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

    /// The generated crate's parameter struct for arms of this model (design/facts.toml).
    pub fn params_type(self) -> &'static str {
        &crate::names::params_type(self.name()).name
    }

    /// The doc comment of that struct (design/facts.toml).
    pub fn params_doc(self) -> &'static str {
        &crate::names::params_type(self.name()).doc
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

/// A validated straight-line function.
#[derive(Debug, Clone)]
pub struct Function {
    pub name: String,
    pub doc: String,
    pub inputs: Vec<Port>,
    pub outputs: Vec<Port>,
    /// Whether the benchmarks time it (design/functions.py `BENCHMARKED`).
    pub benchmark: bool,
    /// Whether the arm crate's `lanes` module prints it on two f64 lanes (design/functions.py
    /// `LANES`: the closed-loop functions).
    pub lanes: bool,
    /// Whether the arm crate's `single` module prints it in f32 (design/functions.py
    /// `DOUBLE_ONLY` names those it leaves out: functions of several outputs).
    pub single: bool,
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

/// Controller constants of an arm, as design/ records them (validated; the generated module
/// prints its constants from [`Export`]s).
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
    /// Arm IR: SHA-256 of the arm and its functions' graphs, which compiled code depends on.
    pub model_hash: Option<String>,
    /// Present for arm IR; absent for fixtures such as the printer-coverage one.
    pub arm: Option<ArmInfo>,
    pub constants: Option<Constants>,
    pub certificate: Option<Certificate>,
    /// What running the designed loop needs; present exactly for arm IR.
    pub sampling: Option<Sampling>,
    /// The generated module's constants, in order; empty for fixtures.
    pub exports: Vec<Export>,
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

/// The element type of an exported constant.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ElementType {
    F64,
    Bool,
    Usize,
    Str,
}

/// One element of an exported constant's value.
#[derive(Debug, Clone, PartialEq)]
pub enum Element {
    /// A finite number, +∞ (`null` in the IR: unbounded) or −∞ (`"-inf"` in the IR).
    F64(f64),
    Bool(bool),
    Usize(usize),
    Str(String),
}

/// One constant of the generated module, as design/ describes it (design/ir.py `exports_ir`):
/// its name, type, value, doc and unit, and whether the `Arm` trait has it.
#[derive(Debug, Clone, PartialEq)]
pub struct Export {
    /// An upper-case Rust identifier.
    pub name: String,
    pub ty: ElementType,
    /// `[]` (a scalar), `[k]` (a vector) or `[rows, cols]` (a row-major matrix).
    pub shape: Vec<usize>,
    /// The elements, row-major (one for a scalar).
    pub elements: Vec<Element>,
    /// The doc comment's lines, which quote the unit.
    pub doc: Vec<String>,
    /// The unit, "" for none.
    pub unit: String,
    /// The `Arm` trait's doc of this item, if the trait has it.
    pub trait_doc: Option<String>,
}

impl Ir {
    /// The exported constant called `name`, if any.
    pub fn export(&self, name: &str) -> Option<&Export> {
        self.exports.iter().find(|e| e.name == name)
    }
}

#[cfg(test)]
mod tests {
    use super::Model;

    #[test]
    fn design_facts_name_the_params_type_of_every_model() {
        for model in [Model::Planar, Model::Spatial] {
            assert!(crate::names::is_reserved_type(model.params_type()), "{}", model.name());
        }
    }
}
