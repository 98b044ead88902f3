//! The study file's schema (design/studies/*.toml): serde types only, every table
//! `deny_unknown_fields`; [`crate::Study::new`] validates the values against an arm.

use serde::Deserialize;

use hinfgen_sim::friction::{Friction, JointFriction};
use hinfgen_sim::{Law, Precision};

pub use crate::plant::PlantFile;

/// A study file as parsed, before the arm-specific checks of [`crate::Study::new`].
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudyFile {
    /// Name of a generated arm.
    pub arm: String,
    /// Simulated time [s].
    pub horizon: f64,
    /// Integrator step [s] (RK4), or output step (Dormand–Prince).
    pub step: f64,
    /// The integrator (default RK4).
    #[serde(default)]
    pub integrator: IntegratorKind,
    /// Relative tolerance of Dormand–Prince.
    #[serde(default = "default_rtol")]
    pub rtol: f64,
    /// Absolute tolerance of Dormand–Prince.
    #[serde(default = "default_atol")]
    pub atol: f64,
    /// Sampling of the discrete 2-norm reported beside the L2 norm [s].
    #[serde(default = "default_norm_sampling")]
    pub norm_sampling: f64,
    /// The controllers' sampling period with zero-order hold [s], a whole number of RK4 steps
    /// (default: continuous). The H∞ battery stays continuous, as the certificate is.
    #[serde(default)]
    pub control_period: Option<f64>,
    /// The reference trajectory.
    pub trajectory: TrajectoryFile,
    /// The actuators' torque limits [N m] per joint, replacing the arm's (`Arm::EFFORT`) for the
    /// saturation of every run and of the battery; `None`: the arm's.
    #[serde(default)]
    pub effort: Option<Vec<f64>>,
    /// Model the joints' position limits as hard stops in the plant (stiff spring–dampers,
    /// `hinfgen_sim::HardStops`); default false: the plant moves freely past them.
    #[serde(default)]
    pub hard_stops: bool,
    /// The constant disturbance T_d the cases switch on with `td = true` (default: none).
    #[serde(default)]
    pub disturbance: DisturbanceFile,
    /// Friction parameters, used by the cases that name a friction model.
    pub friction: FrictionFile,
    /// Controllers; each runs on every case.
    pub controllers: Vec<ControllerFile>,
    /// Disturbance and friction cases.
    pub cases: Vec<CaseFile>,
    /// The paper's Table 1, if any, for comparison in the report.
    #[serde(default)]
    pub paper_table: Vec<PaperRow>,
    /// The empirical H∞ check; `None` skips it.
    pub battery: Option<BatteryFile>,
    /// The simulated plant, when it differs from the controller's model; `None`: the model.
    pub plant: Option<PlantFile>,
    /// A Monte Carlo sweep over an uncertain plant; `None` skips it.
    pub uncertainty: Option<UncertaintyFile>,
    /// A markdown file of commentary on this study, relative to the study file, included in its
    /// report (see the report crate, `hinfgen-report`, for its placeholders); `None`: no commentary.
    pub notes: Option<String>,
}

/// The study file's `integrator`, and the CLI's `--integrator`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "snake_case")]
pub enum IntegratorKind {
    /// Classical Runge–Kutta at the fixed `step`.
    #[default]
    Rk4,
    /// Adaptive Dormand–Prince 5(4) with `rtol` and `atol`, output every `step`.
    DormandPrince,
}

impl std::fmt::Display for IntegratorKind {
    /// The name as study files spell it.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            IntegratorKind::Rk4 => "rk4",
            IntegratorKind::DormandPrince => "dormand_prince",
        })
    }
}

/// A `[[controllers]]` entry's `law`, and the CLI's `--controller`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "snake_case")]
pub enum LawKind {
    /// Computed torque, eq. (7).
    Ctc,
    /// The H∞ law, eq. (9).
    Hinf,
}

impl LawKind {
    /// The law, with the H∞ law's weight `r` where given and the arm's designed `designed_r`
    /// otherwise. The one place a file's law becomes a [`Law`].
    #[must_use]
    pub fn law(self, r: Option<f64>, designed_r: f64) -> Law {
        match self {
            LawKind::Ctc => Law::ComputedTorque,
            LawKind::Hinf => Law::Hinf { r: r.unwrap_or(designed_r) },
        }
    }

    /// Whether the law takes a control weight `r`.
    #[must_use]
    pub fn takes_weight(self) -> bool {
        self.law(None, 1.0).control_weight().is_some()
    }
}

/// A `[[controllers]]` entry's `precision`: the arithmetic its law computes the command in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PrecisionKind {
    /// The generated f64 laws.
    #[default]
    F64,
    /// The arm crate's single-precision laws (its module `single`), as a microcontroller runs
    /// them, against the f64 plant.
    F32,
}

impl PrecisionKind {
    /// The simulator's precision. The one place a file's precision becomes a [`Precision`].
    #[must_use]
    pub fn precision(self) -> Precision {
        match self {
            PrecisionKind::F64 => Precision::F64,
            PrecisionKind::F32 => Precision::F32,
        }
    }
}

/// A friction model by name: a `[[cases]]` entry's `friction`, and the CLI's `--friction`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "snake_case")]
pub enum FrictionModel {
    /// No friction.
    None,
    /// Coulomb plus viscous.
    Coulomb,
    /// Dahl.
    Dahl,
    /// LuGre.
    Lugre,
}

impl FrictionModel {
    /// The name as study files spell it.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            FrictionModel::None => "none",
            FrictionModel::Coulomb => "coulomb",
            FrictionModel::Dahl => "dahl",
            FrictionModel::Lugre => "lugre",
        }
    }

    /// The friction of a joint with parameters `p` under this model.
    #[must_use]
    pub fn of(self, p: &JointFriction) -> Friction {
        match self {
            FrictionModel::None => Friction::None,
            FrictionModel::Coulomb => Friction::CoulombViscous { fc: p.fc, fv: p.sigma1 },
            FrictionModel::Dahl => Friction::Dahl { sigma0: p.sigma0, fc: p.fc, sigma1: p.sigma1 },
            FrictionModel::Lugre => {
                Friction::LuGre { sigma0: p.sigma0, sigma1: p.sigma1, sigma2: p.sigma2, fc: p.fc, fs: p.fs, vs: p.vs }
            }
        }
    }
}

/// The `[trajectory]` table's `kind`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TrajectoryKind {
    /// Cubic from `q0_deg` to `qf_deg` in `tf`.
    Cubic,
    /// Quintic from `q0_deg` to `qf_deg` in `tf`.
    Quintic,
    /// Piecewise cubic through `points_deg` at `times`.
    ViaPoints,
}
fn default_rtol() -> f64 {
    1e-8
}
fn default_atol() -> f64 {
    1e-10
}
fn default_norm_sampling() -> f64 {
    1e-3
}

/// The `[trajectory]` table: a [`hinfgen_sim::trajectory::Trajectory`] in degrees.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrajectoryFile {
    /// The kind of trajectory.
    pub kind: TrajectoryKind,
    /// Start per joint (cubic, quintic) [deg].
    #[serde(default)]
    pub q0_deg: Vec<f64>,
    /// End per joint (cubic, quintic) [deg].
    #[serde(default)]
    pub qf_deg: Vec<f64>,
    /// Duration (cubic, quintic) [s].
    #[serde(default)]
    pub tf: f64,
    /// Times of the via points, strictly increasing (via_points) [s].
    #[serde(default)]
    pub times: Vec<f64>,
    /// Via points, one per time, each per joint (via_points) [deg].
    #[serde(default)]
    pub points_deg: Vec<Vec<f64>>,
}

/// The `[disturbance]` table.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DisturbanceFile {
    /// The constant disturbance T_d [N m]; `None`: no T_d (then no case may set `td = true`).
    pub td: Option<Vec<f64>>,
}

/// One disturbance signal of a case's `disturbance = [...]` list, by its `kind`; a case's
/// signals are summed, with T_d when the case sets `td = true`. Torques are per joint [N m].
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum SignalFile {
    /// `value` for the whole run.
    Constant {
        /// Torque per joint [N m].
        value: Vec<f64>,
    },
    /// `value` from `at` on.
    Step {
        /// Onset [s], >= 0.
        at: f64,
        /// Torque per joint [N m].
        value: Vec<f64>,
    },
    /// `value` from `at` for `duration`, zero before and after.
    Pulse {
        /// Onset [s], >= 0.
        at: f64,
        /// Length [s], > 0.
        duration: f64,
        /// Torque per joint [N m].
        value: Vec<f64>,
    },
    /// amplitude · sin(2π frequency t + phase).
    Sinusoid {
        /// Amplitude per joint [N m].
        amplitude: Vec<f64>,
        /// Frequency [Hz], > 0.
        frequency: f64,
        /// Phase at t = 0 [rad] (default 0).
        #[serde(default)]
        phase: f64,
    },
    /// A linear chirp from `f0` to `f1` over `duration`, then held at `f1`.
    Chirp {
        /// Amplitude per joint [N m].
        amplitude: Vec<f64>,
        /// Frequency at t = 0 [Hz], >= 0.
        f0: f64,
        /// Frequency at `duration` [Hz], >= 0.
        f1: f64,
        /// Length of the sweep [s], > 0.
        duration: f64,
    },
    /// Seeded band-limited noise: a sum of sinusoids below `cutoff`, of RMS `rms` per joint.
    Noise {
        /// RMS per joint [N m], >= 0.
        rms: Vec<f64>,
        /// Highest frequency [Hz], > 0.
        cutoff: f64,
        /// Seed of the draw.
        seed: u64,
    },
    /// A replayed time series: CSV rows `t, w1, …, wN` (the format of `hinfgen run
    /// --disturbance-csv`), relative to the study file.
    Csv {
        /// The CSV file, relative to the study file.
        path: String,
    },
}

impl SignalFile {
    /// The kind as study files spell it.
    #[must_use]
    pub fn kind(&self) -> &'static str {
        match self {
            SignalFile::Constant { .. } => "constant",
            SignalFile::Step { .. } => "step",
            SignalFile::Pulse { .. } => "pulse",
            SignalFile::Sinusoid { .. } => "sinusoid",
            SignalFile::Chirp { .. } => "chirp",
            SignalFile::Noise { .. } => "noise",
            SignalFile::Csv { .. } => "csv",
        }
    }
}

/// Per-joint friction parameters (paper section 4).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrictionFile {
    /// Stiffness σ₀ of Dahl and LuGre [N m/rad].
    pub sigma0: Vec<f64>,
    /// Viscous coefficient σ₁, also F_v of Coulomb–viscous [N m s/rad].
    pub sigma1: Vec<f64>,
    /// LuGre damping σ₂ [N m s/rad].
    pub sigma2: Vec<f64>,
    /// Coulomb level F_c [N m].
    pub fc: Vec<f64>,
    /// LuGre stiction level F_s [N m].
    pub fs: Vec<f64>,
    /// LuGre Stribeck velocity v_s [rad/s].
    pub vs: Vec<f64>,
}

/// A `[[controllers]]` entry.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerFile {
    /// Identifier, used in run names and by [`PaperRow::controller`].
    pub name: String,
    /// Label in the report.
    pub label: String,
    /// The control law.
    pub law: LawKind,
    /// Control weight of the H∞ law (default: the arm's designed r).
    pub r: Option<f64>,
    /// The arithmetic of the law: `"f64"` (default) or `"f32"`, the arm crate's
    /// single-precision functions (inputs rounded once to f32, f32 arithmetic, the torque
    /// widened to f64) driving the f64 plant.
    #[serde(default)]
    pub precision: PrecisionKind,
    /// K_p [1/s²] instead of the arm's: a number (times I), a list (the diagonal) or rows.
    /// With any of `kp`, `kv`, `q`, `w`, P is solved again and β* estimated (hinfgen-sim's
    /// `ControllerDesign::redesigned`).
    #[serde(default)]
    pub kp: Option<GainFile>,
    /// K_v [1/s] instead of the arm's, in the same forms.
    #[serde(default)]
    pub kv: Option<GainFile>,
    /// Q (2n × 2n) instead of the arm's, in the same forms.
    #[serde(default)]
    pub q: Option<GainFile>,
    /// W (2n × 2n) instead of the arm's, in the same forms.
    #[serde(default)]
    pub w: Option<GainFile>,
    /// A payload the controller knows, in its model on the last link (`[plant.payload]`'s
    /// form): the laws run on the model with it attached, and β* is estimated again.
    #[serde(default)]
    pub payload: Option<crate::plant::PayloadFile>,
}

impl ControllerFile {
    /// Whether `other` runs the same law with the same weight, gains and weights as this entry
    /// (its name, label and precision aside), with no payload in either model: the pair whose
    /// runs differ by their arithmetic alone.
    #[must_use]
    pub fn same_law_as(&self, other: &ControllerFile) -> bool {
        self.law == other.law
            && self.r == other.r
            && self.kp == other.kp
            && self.kv == other.kv
            && self.q == other.q
            && self.w == other.w
            && self.payload.is_none()
            && other.payload.is_none()
    }
}

/// A gain or weight matrix as the arm files write it: a number (times I), a list (the
/// diagonal) or a list of rows.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum GainFile {
    /// s I.
    Scalar(f64),
    /// diag(v).
    Diagonal(Vec<f64>),
    /// The rows.
    Rows(Vec<Vec<f64>>),
}

impl GainFile {
    /// The `size` × `size` matrix, as rows; `Err` says what shape it must have.
    pub fn rows(&self, size: usize) -> Result<Vec<Vec<f64>>, String> {
        let unit = |i: usize, j: usize, x: f64| if i == j { x } else { 0.0 };
        match self {
            GainFile::Scalar(x) => Ok((0..size).map(|i| (0..size).map(|j| unit(i, j, *x)).collect()).collect()),
            GainFile::Diagonal(v) if v.len() == size => {
                Ok((0..size).map(|i| (0..size).map(|j| unit(i, j, v[i])).collect()).collect())
            }
            GainFile::Rows(m) if m.len() == size && m.iter().all(|r| r.len() == size) => Ok(m.clone()),
            _ => Err(format!(
                "must be a number, a list of {size} numbers (the diagonal) or {size} rows of {size} numbers"
            )),
        }
    }
}

/// A `[[cases]]` entry: whether T_d acts, its own disturbance signals, and which friction model.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseFile {
    /// Identifier, used in run names and by [`PaperRow::case`].
    pub name: String,
    /// Label in the report.
    pub label: String,
    /// Whether T_d acts (default: no).
    #[serde(default)]
    pub td: bool,
    /// The case's disturbance signals, summed with T_d (default: none).
    #[serde(default)]
    pub disturbance: Vec<SignalFile>,
    /// The friction model.
    pub friction: FrictionModel,
}

impl CaseFile {
    /// Whether a disturbance torque acts besides friction: T_d or any signal.
    #[must_use]
    pub fn disturbed(&self) -> bool {
        self.td || !self.disturbance.is_empty()
    }
}

/// A row of the paper's Table 1, to be set beside ours.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PaperRow {
    /// The [`ControllerFile::name`] it stands beside.
    pub controller: String,
    /// The [`CaseFile::name`] it stands beside.
    pub case: String,
    /// The paper's row label.
    pub row: String,
    /// The paper's max |e| per joint [rad].
    pub max_e: Vec<f64>,
    /// The paper's 2-norm of e per joint, set beside our discrete norm.
    pub norm: Vec<f64>,
}

/// The `[battery]` table: the empirical H∞ check of [`crate::run_battery`].
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BatteryFile {
    /// Control weights of the H∞ law to check (computed torque is always checked).
    pub r: Vec<f64>,
}

/// A study file's `[uncertainty]` table.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UncertaintyFile {
    /// Number of samples, 1 to [`crate::sweep::MAX_SAMPLES`] (0 when the file gives none, which
    /// validation refuses).
    #[serde(default)]
    pub samples: usize,
    /// Seed of the draws.
    pub seed: u64,
    /// The controllers to sweep, by name (default: every controller of the study).
    #[serde(default)]
    pub controllers: Vec<String>,
    /// The cases to sweep, by name (default: every case of the study).
    #[serde(default)]
    pub cases: Vec<String>,
    /// The uncertain parameters (`[[uncertainty.parameters]]`).
    pub parameters: Vec<ParameterFile>,
    /// A search for the worst plant in the box, after the sweep (`None`: no search).
    #[serde(default)]
    pub worst_case: Option<WorstCaseFile>,
}

/// `[uncertainty] worst_case = { metric = "...", budget = N }`: a particle swarm over the box of
/// the uncertain factors, started from the sweep's worst samples, that maximises `metric` per
/// swept controller and case (see [`crate::worst`]).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WorstCaseFile {
    /// What the search maximises.
    pub metric: WorstMetric,
    /// The most simulations the search may run per controller and case, a whole number from 1
    /// to [`crate::sweep::MAX_BUDGET`] (read as a number, so that validation can name a
    /// fraction).
    pub budget: f64,
}

/// The metric the worst-case search maximises, of one run's tracking error e = q_ref − q.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WorstMetric {
    /// The largest |e| over the joints and the run [rad].
    MaxAbsE,
    /// ‖e‖ L2 of the error vector, sqrt(Σ_j ‖e_j‖²_L2) [rad √s].
    L2E,
    /// `max_abs_e` relative to the same controller's on the same case on the study's own plant
    /// (every factor 1): how many times the nominal plant's peak error the plant gives.
    Ratio,
}

/// One uncertain parameter: a factor drawn independently for each link (or joint) it names.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParameterFile {
    /// A plant parameter of the arm (`mass`, `com`, `inertia`, and `length` for planar arms),
    /// `payload.mass`, `payload.com` (the payload's offset) or `friction.<name>` (`sigma0`,
    /// `sigma1`, `sigma2`, `fc`, `fs`, `vs`).
    pub name: String,
    /// The links (or joints), counted from 1 (default: all; not for `payload.*`).
    #[serde(default)]
    pub links: Vec<usize>,
    /// How the factor is distributed.
    pub distribution: DistributionKind,
    /// Uniform: factor in [1 − spread, 1 + spread], 0 < spread < 1. Normal: factor 1 + spread·N(0, 1)
    /// truncated to ±3 spread, 0 < spread < 1/3.
    pub spread: f64,
}

/// The distribution of a factor.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DistributionKind {
    /// Uniform in [1 − spread, 1 + spread].
    Uniform,
    /// Normal with mean 1 and standard deviation `spread`, truncated at ±3 standard deviations.
    Normal,
}
