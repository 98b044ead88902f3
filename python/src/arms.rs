//! The compiled arms as data the bindings read at run time: each arm's function table, its
//! designed controller and nominal parameters in the flat column-major layout of
//! [`Function::call`], and its constants. Built once from `for_each_arm!`, so a new arm needs
//! no edit here.

use std::sync::OnceLock;

use hinfgen_generated::{Arm, Function, ParamSet};

/// The controller design's inputs of the generated laws, in the order `Design` lists them.
pub const DESIGN_NAMES: [&str; 5] = ["kp", "kv", "p21", "p22", "r"];

/// A constant of an arm, as Python will see it.
pub enum Constant {
    /// A number.
    Float(f64),
    /// A count.
    Int(usize),
    /// A flag.
    Bool(bool),
    /// A text (the model hash).
    Text(&'static str),
    /// A vector (one value per joint).
    Vector(Vec<f64>),
    /// A matrix, row by row.
    Matrix(Vec<Vec<f64>>),
    /// Names (the joints).
    Names(Vec<&'static str>),
    /// Named constants (the nominal parameters).
    Table(Vec<(&'static str, Constant)>),
}

/// Times a function of an arm called directly: (function, q, qd, tau, rounds) → ns per call per round.
pub type TimeNative = fn(&str, &[f64], &[f64], &[f64], usize) -> Result<Vec<f64>, String>;

/// One compiled arm.
pub struct ArmInfo {
    /// The arm's name (its module's).
    pub name: &'static str,
    /// Its number of joints.
    pub n: usize,
    /// Its joints' names.
    pub joints: Vec<&'static str>,
    /// Every generated function, callable by name on flat slices: those with one output, then
    /// those with several (the closed-loop functions, outputs concatenated).
    pub functions: Vec<&'static Function>,
    /// The designed K_p, K_v, P21, P22 (column-major) and r, by [`DESIGN_NAMES`].
    pub design: Vec<Vec<f64>>,
    /// The names of the `*_param` functions' parameters.
    pub param_names: &'static [&'static str],
    /// How many numbers one link holds of each parameter.
    pub param_sizes: &'static [usize],
    /// The nominal parameters, flat column-major (n × size), by `param_names`.
    pub nominal: Vec<Vec<f64>>,
    /// The constants of `arm.constants`, in a fixed order.
    pub constants: Vec<(&'static str, Constant)>,
    /// Simulates one closed-loop run of this arm (see [`crate::sim`]).
    pub simulate: fn(&crate::sim::Request) -> Result<crate::sim::Output, String>,
    /// Times `mass_matrix` or `forward_dynamics` called directly in Rust (see [`crate::timing`]).
    pub time_native: TimeNative,
}

impl ArmInfo {
    /// The function called `name`, with its index.
    pub fn function(&self, name: &str) -> Option<(usize, &'static Function)> {
        self.functions.iter().copied().enumerate().find(|(_, f)| f.name == name)
    }
}

/// A row-major matrix, column-major and flat.
pub fn column_major<const R: usize, const C: usize>(m: &[[f64; C]; R]) -> Vec<f64> {
    (0..R * C).map(|k| m[k % R][k / R]).collect()
}

fn rows<const C: usize>(m: &[[f64; C]]) -> Vec<Vec<f64>> {
    m.iter().map(|r| r.to_vec()).collect()
}

/// The flat nominal value of each parameter: link i's block of parameter k at i + n·j.
fn nominal<P: ParamSet>(p: &P, n: usize) -> Vec<Vec<f64>> {
    P::SIZES
        .iter()
        .enumerate()
        .map(|(k, &size)| {
            let mut flat = vec![0.0; n * size];
            for link in 0..n {
                for (j, v) in p.block(k, link).iter().enumerate() {
                    flat[j * n + link] = *v;
                }
            }
            flat
        })
        .collect()
}

/// The module-level constants that are not part of the `Arm` trait.
struct Extra {
    q: Vec<Vec<f64>>,
    w: Vec<Vec<f64>>,
    p: Vec<Vec<f64>>,
    beta_star_at: Vec<f64>,
    fastest_rate: f64,
    rk4_step_max: f64,
}

fn info<A: Arm<N>, const N: usize>(extra: Extra) -> ArmInfo {
    let d = A::DESIGN;
    let design = vec![column_major(&d.kp), column_major(&d.kv), column_major(&d.p21), column_major(&d.p22), vec![d.r]];
    let names = <A::Params as ParamSet>::NAMES;
    let nominal_flat = nominal(&A::NOMINAL, N);
    let nominal_rows =
        names.iter().zip(<A::Params as ParamSet>::SIZES).zip(&nominal_flat).map(|((name, &size), flat)| {
            let value = if size == 1 {
                Constant::Vector(flat.clone())
            } else {
                Constant::Matrix((0..N).map(|i| (0..size).map(|j| flat[j * N + i]).collect()).collect())
            };
            (*name, value)
        });
    use Constant::{Bool, Float, Int, Matrix, Names, Text, Vector};
    let mut constants = vec![
        ("NAME", Text(A::NAME)),
        ("N", Int(N)),
        ("MODEL_HASH", Text(A::MODEL_HASH)),
        ("JOINTS", Names(A::JOINTS.to_vec())),
        ("EFFORT", Vector(A::EFFORT.to_vec())),
        ("Q_MIN", Vector(A::Q_MIN.to_vec())),
        ("Q_MAX", Vector(A::Q_MAX.to_vec())),
        ("QD_MAX", Vector(A::QD_MAX.to_vec())),
        ("DAMPING", Vector(A::DAMPING.to_vec())),
        ("FRICTION", Vector(A::FRICTION.to_vec())),
        ("GRAVITY", Float(A::GRAVITY)),
        ("REACH", Float(A::REACH)),
        ("RELATIVE_ANGLES", Bool(A::RELATIVE_ANGLES)),
        ("KP", Matrix(rows(&d.kp))),
        ("KV", Matrix(rows(&d.kv))),
        ("Q", Matrix(extra.q)),
        ("W", Matrix(extra.w)),
        ("R", Float(A::R)),
        ("P", Matrix(extra.p)),
        ("P21", Matrix(rows(&d.p21))),
        ("P22", Matrix(rows(&d.p22))),
        ("BETA_STAR", Float(A::BETA_STAR)),
        ("BETA_STAR_AT", Vector(extra.beta_star_at)),
        ("GAMMA_STAR", Float(A::GAMMA_STAR)),
        ("GAMMA_CTC_STAR", Float(A::GAMMA_CTC_STAR)),
        ("FASTEST_RATE", Float(extra.fastest_rate)),
        ("MAX_CONTROL_PERIOD", Float(A::MAX_CONTROL_PERIOD)),
        ("MAX_CONTROL_PERIOD_AT", Vector(A::MAX_CONTROL_PERIOD_AT.to_vec())),
        ("RK4_STEP_MAX", Float(extra.rk4_step_max)),
    ];
    constants.push(("NOMINAL", Constant::Table(nominal_rows.collect())));
    ArmInfo {
        name: A::NAME,
        n: N,
        joints: A::JOINTS.to_vec(),
        functions: A::FUNCTIONS.iter().chain(A::TUPLE_FUNCTIONS).collect(),
        design,
        param_names: names,
        param_sizes: <A::Params as ParamSet>::SIZES,
        nominal: nominal_flat,
        constants,
        simulate: crate::sim::simulate::<A, N>,
        time_native: crate::timing::time::<A, N>,
    }
}

/// Every compiled arm, in the generated crate's order.
pub fn arms() -> &'static [ArmInfo] {
    static ARMS: OnceLock<Vec<ArmInfo>> = OnceLock::new();
    ARMS.get_or_init(|| {
        let mut all = Vec::new();
        macro_rules! push {
            ($module:ident, $ty:ident, $n:literal) => {
                all.push(info::<hinfgen_generated::$module::$ty, $n>(Extra {
                    q: rows(&hinfgen_generated::$module::Q),
                    w: rows(&hinfgen_generated::$module::W),
                    p: rows(&hinfgen_generated::$module::P),
                    beta_star_at: hinfgen_generated::$module::BETA_STAR_AT.to_vec(),
                    fastest_rate: hinfgen_generated::$module::FASTEST_RATE,
                    rk4_step_max: hinfgen_generated::$module::RK4_STEP_MAX,
                }));
            };
        }
        hinfgen_generated::for_each_arm!(push);
        all
    })
}

/// The arm called `name`, or the one-line error that lists the arms.
pub fn find(name: &str) -> Result<(usize, &'static ArmInfo), String> {
    arms().iter().enumerate().find(|(_, a)| a.name == name).ok_or_else(|| {
        let names: Vec<&str> = arms().iter().map(|a| a.name).collect();
        format!("arm: unknown arm {name:?}; generated arms are {}", names.join(", "))
    })
}
