//! Study files (design/studies/*.toml): the paper's simulation setup, validated, and run.

use std::path::Path;

use serde::Deserialize;

use crate::arm::Arm;
use crate::disturbance::{RandomSignal, Signal};
use crate::friction::Friction;
pub use crate::friction::{FrictionModel, GENERIC_FRICTION, JointFriction};
use crate::plant::Plant;
pub use crate::plant::PlantFile;
use crate::sim::{self, Integrator, Law, Metrics, Run, Scenario};
use crate::trajectory::Trajectory;

/// A bad study file or a failed run, with the file and the field.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// The file could not be read.
    #[error("{path}: cannot read: {source}")]
    Read {
        /// The study file.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The file is not valid TOML or does not match [`StudyFile`].
    #[error("{path}: {message}")]
    Parse {
        /// The study file.
        path: String,
        /// The parser's message, on one line.
        message: String,
    },
    /// A field has a bad value.
    #[error("{path}: {field}: {message}")]
    Field {
        /// The study file.
        path: String,
        /// The field's dotted path, e.g. `trajectory.q0_deg`.
        field: String,
        /// What is wrong.
        message: String,
    },
    /// A run stopped early.
    #[error("{path}: run {run}: {source}")]
    Run {
        /// The study file.
        path: String,
        /// The run, as `controller/case`.
        run: String,
        /// Why the simulation stopped.
        source: Box<sim::SimError>,
    },
}

/// A study file as parsed, before the arm-specific checks of [`Study::new`].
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
    /// The constant disturbance.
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
    pub uncertainty: Option<crate::robustness::UncertaintyFile>,
    /// A markdown file of commentary on this study, relative to the study file, included in its
    /// report (see `crate::report` for its placeholders); `None`: no commentary.
    pub notes: Option<String>,
}

/// The study file's `integrator`, and the CLI's `--integrator`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize, clap::ValueEnum)]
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
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
pub enum LawKind {
    /// Computed torque, eq. (7).
    Ctc,
    /// The H∞ law, eq. (9).
    Hinf,
}

impl LawKind {
    /// The law, with the H∞ law's weight `r` where given and the arm's designed `designed_r`
    /// otherwise.
    #[must_use]
    pub fn law(self, r: Option<f64>, designed_r: f64) -> Law {
        match self {
            LawKind::Ctc => Law::ComputedTorque,
            LawKind::Hinf => Law::Hinf { r: r.unwrap_or(designed_r) },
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

/// The `[trajectory]` table: a [`Trajectory`] in degrees.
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
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DisturbanceFile {
    /// The constant disturbance T_d [N m].
    pub td: Vec<f64>,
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
}

/// A `[[cases]]` entry: whether T_d acts, and which friction model.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseFile {
    /// Identifier, used in run names and by [`PaperRow::case`].
    pub name: String,
    /// Label in the report.
    pub label: String,
    /// Whether T_d acts.
    pub td: bool,
    /// The friction model.
    pub friction: FrictionModel,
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

/// The `[battery]` table: the empirical H∞ check of [`run_battery`].
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BatteryFile {
    /// Control weights of the H∞ law to check (computed torque is always checked).
    pub r: Vec<f64>,
}

/// Read and validate a study file (shape only; arm-specific checks happen in [`Study::new`]).
pub fn load(path: &Path) -> Result<StudyFile, StudyError> {
    let p = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| StudyError::Read { path: p.clone(), source })?;
    toml::from_str(&text).map_err(|e| StudyError::Parse { path: p, message: parse_message(&text, &e) })
}

/// One line for a TOML or schema error: `line L: <message> (in `<the line>`)`, so that a wrong
/// name shows its key and the names allowed.
fn parse_message(text: &str, e: &toml::de::Error) -> String {
    let message = e.message().trim_end().replace('\n', " ");
    match e.span() {
        Some(span) => {
            let line = text[..span.start.min(text.len())].matches('\n').count() + 1;
            let source = text.lines().nth(line - 1).unwrap_or_default().trim();
            format!("line {line}: {message} (in `{source}`)")
        }
        None => message,
    }
}

/// One run of the study: a controller on a case.
#[derive(Debug, Clone)]
pub struct RunResult<const N: usize> {
    /// The controller.
    pub controller: ControllerFile,
    /// The case.
    pub case: CaseFile,
    /// The simulation.
    pub run: Run<N>,
    /// sqrt(Σ e(t_k)²) at the study's norm sampling.
    pub discrete_norm: [f64; N],
}

/// A validated study for arm `A`.
pub struct Study<const N: usize> {
    /// The file as parsed.
    pub file: StudyFile,
    /// Where it was read from, for error messages.
    pub path: String,
    /// The reference, converted to radians.
    pub trajectory: Trajectory<N>,
    /// The constant disturbance T_d [N m].
    pub td: [f64; N],
    /// The friction parameters, checked to have N values each.
    pub friction: FrictionFile,
    /// The integrator the file selects.
    pub integrator: Integrator,
}

impl<const N: usize> Study<N> {
    fn field(&self, field: &str, message: impl Into<String>) -> StudyError {
        StudyError::Field { path: self.path.clone(), field: field.to_owned(), message: message.into() }
    }

    /// Validate `file` against an arm with N joints.
    pub fn new(file: StudyFile, path: &str) -> Result<Self, StudyError> {
        let err = |field: &str, message: String| StudyError::Field {
            path: path.to_owned(),
            field: field.to_owned(),
            message,
        };
        let vector = |field: &str, v: &[f64]| -> Result<[f64; N], StudyError> {
            if v.len() != N {
                return Err(err(
                    field,
                    format!("must list {N} values (one per joint of arm {}), got {}", file.arm, v.len()),
                ));
            }
            if v.iter().any(|x| !x.is_finite()) {
                return Err(err(field, "values must be finite".to_owned()));
            }
            Ok(core::array::from_fn(|i| v[i]))
        };
        let positive = |field: &str, x: f64| {
            if x.is_finite() && x > 0.0 { Ok(x) } else { Err(err(field, format!("must be finite and > 0, got {x}"))) }
        };
        positive("horizon", file.horizon)?;
        positive("step", file.step)?;
        positive("norm_sampling", file.norm_sampling)?;
        sim::recorded_samples::<N>(file.horizon, file.step).map_err(|m| err("step", m))?;
        if sim::whole_steps(file.norm_sampling, file.step).is_none() {
            return Err(err("norm_sampling", format!("must be a whole number of steps ({} s)", file.step)));
        }
        if let Some(p) = file.control_period {
            positive("control_period", p)?;
            if file.integrator != IntegratorKind::Rk4 || sim::whole_steps(p, file.step).is_none() {
                return Err(err(
                    "control_period",
                    format!("must be a whole number (>= 1) of RK4 steps ({} s), got {p} s", file.step),
                ));
            }
        }
        let integrator = match file.integrator {
            IntegratorKind::Rk4 => Integrator::Rk4 { h: file.step },
            IntegratorKind::DormandPrince => Integrator::DormandPrince {
                rtol: positive("rtol", file.rtol)?,
                atol: positive("atol", file.atol)?,
                h: file.step,
            },
        };
        let deg = std::f64::consts::PI / 180.0;
        let t = &file.trajectory;
        let trajectory = match t.kind {
            TrajectoryKind::Cubic | TrajectoryKind::Quintic => {
                let q0 = vector("trajectory.q0_deg", &t.q0_deg)?.map(|x| x * deg);
                let qf = vector("trajectory.qf_deg", &t.qf_deg)?.map(|x| x * deg);
                let tf = positive("trajectory.tf", t.tf)?;
                if t.kind == TrajectoryKind::Cubic {
                    Trajectory::Cubic { q0, qf, tf }
                } else {
                    Trajectory::Quintic { q0, qf, tf }
                }
            }
            TrajectoryKind::ViaPoints => {
                if t.times.len() < 2 || t.times.len() != t.points_deg.len() {
                    return Err(err(
                        "trajectory.times",
                        "via_points needs >= 2 times and one point per time".to_owned(),
                    ));
                }
                if t.times.windows(2).any(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater)) {
                    return Err(err("trajectory.times", "must be strictly increasing".to_owned()));
                }
                let points = t
                    .points_deg
                    .iter()
                    .enumerate()
                    .map(|(k, p)| vector(&format!("trajectory.points_deg[{k}]"), p).map(|a| a.map(|x| x * deg)))
                    .collect::<Result<Vec<_>, _>>()?;
                Trajectory::ViaPoints { times: t.times.clone(), points }
            }
        };
        if file.integrator == IntegratorKind::Rk4
            && let Some(t) = trajectory.off_grid(file.step)
        {
            return Err(err(
                "step",
                format!(
                    "RK4 needs the trajectory's breakpoint t = {t} s to be a whole number of steps ({} s)",
                    file.step
                ),
            ));
        }
        let td = vector("disturbance.td", &file.disturbance.td)?;
        let f = &file.friction;
        for (name, v) in [
            ("sigma0", &f.sigma0),
            ("sigma1", &f.sigma1),
            ("sigma2", &f.sigma2),
            ("fc", &f.fc),
            ("fs", &f.fs),
            ("vs", &f.vs),
        ] {
            let v = vector(&format!("friction.{name}"), v)?;
            if v.iter().any(|x| *x < 0.0) || (["sigma0", "fc", "vs"].contains(&name) && v.iter().any(|x| *x <= 0.0)) {
                return Err(err(
                    &format!("friction.{name}"),
                    "must be > 0 (sigma0, fc, vs) or >= 0 (sigma1, sigma2, fs)".to_owned(),
                ));
            }
        }
        // Names become file names (csv/<controller>_<case>.csv, figure stems): a plain word each,
        // and no two alike.
        let word = |n: &str| {
            !n.is_empty() && n.len() <= 64 && n.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
        };
        for (table, names) in [
            ("controllers", file.controllers.iter().map(|c| c.name.as_str()).collect::<Vec<_>>()),
            ("cases", file.cases.iter().map(|c| c.name.as_str()).collect()),
        ] {
            for (i, n) in names.iter().enumerate() {
                if !word(n) {
                    return Err(err(
                        &format!("{table}[{i}].name"),
                        format!("{n:?} must be 1 to 64 ASCII letters, digits, '_' or '-' (it names output files)"),
                    ));
                }
                if names[..i].contains(n) {
                    return Err(err(&format!("{table}[{i}].name"), format!("{n:?} is used twice")));
                }
            }
        }
        if file.controllers.is_empty() {
            return Err(err("controllers", "must list at least one controller".to_owned()));
        }
        for (i, c) in file.controllers.iter().enumerate() {
            if let Some(r) = c.r {
                positive(&format!("controllers[{i}].r"), r)?;
                if c.law == LawKind::Ctc {
                    return Err(err(&format!("controllers[{i}].r"), "only allowed with law = \"hinf\"".to_owned()));
                }
            }
        }
        if file.cases.is_empty() {
            return Err(err("cases", "must list at least one case".to_owned()));
        }
        for (i, row) in file.paper_table.iter().enumerate() {
            if !file.controllers.iter().any(|c| c.name == row.controller)
                || !file.cases.iter().any(|c| c.name == row.case)
            {
                return Err(err(
                    &format!("paper_table[{i}]"),
                    format!(
                        "names controller {:?} / case {:?}, which the study does not define",
                        row.controller, row.case
                    ),
                ));
            }
            vector(&format!("paper_table[{i}].max_e"), &row.max_e)?;
            vector(&format!("paper_table[{i}].norm"), &row.norm)?;
        }
        if let Some(b) = &file.battery {
            for (i, r) in b.r.iter().enumerate() {
                positive(&format!("battery.r[{i}]"), *r)?;
            }
        }
        if let Some(notes) = &file.notes {
            let p = Path::new(path).parent().unwrap_or(Path::new("")).join(notes);
            if let Err(e) = std::fs::metadata(&p)
                .and_then(|m| if m.is_file() { Ok(()) } else { Err(std::io::Error::other("not a file")) })
            {
                return Err(err("notes", format!("cannot read {}: {e}", p.display())));
            }
        }
        let friction = file.friction.clone();
        Ok(Study { path: path.to_owned(), trajectory, td, friction, integrator, file })
    }

    /// Every joint's friction parameters, as the study's `[friction]` table gives them.
    pub fn joints(&self) -> [JointFriction; N] {
        let f = &self.friction;
        core::array::from_fn(|i| JointFriction {
            sigma0: f.sigma0[i],
            sigma1: f.sigma1[i],
            sigma2: f.sigma2[i],
            fc: f.fc[i],
            fs: f.fs[i],
            vs: f.vs[i],
        })
    }

    /// The friction of every joint for a model, with this study's parameters.
    pub fn friction_model(&self, model: FrictionModel) -> [Friction; N] {
        self.joints().map(|j| j.model(model))
    }

    /// The plant's joint friction parameters: the study's, with `[plant.friction]` replacing them.
    pub fn plant_joints<P>(&self, plant: &Plant<P>) -> [JointFriction; N] {
        let mut joints = self.joints();
        plant.friction.apply(&mut joints);
        joints
    }

    /// The control law of a controller entry for arm `A`.
    pub fn law<A: Arm<N>>(&self, c: &ControllerFile) -> Law {
        c.law.law(c.r, A::R)
    }

    /// The simulated plant of the `[plant]` table (the model without one). Errors name the
    /// field, e.g. `plant.scale.mass`.
    pub fn plant<A: Arm<N>>(&self) -> Result<Plant<A::Params>, StudyError> {
        let file = self.file.plant.clone().unwrap_or_default();
        Plant::new(&file, A::NOMINAL, N).map_err(|e| self.field(&format!("plant.{}", e.field), e.message))
    }

    /// The simulated plant's parameters (payload attached) and joint friction parameters, as
    /// the study's runs use them.
    pub fn simulated<A: Arm<N>>(&self) -> Result<(A::Params, [JointFriction; N]), StudyError> {
        let plant = self.plant::<A>()?;
        let params = plant.simulated().map_err(|e| self.field(&format!("plant.{}", e.field), e.message))?;
        Ok((params, self.plant_joints(&plant)))
    }

    /// How the simulated plant differs from the model, for reports.
    pub fn plant_text(&self) -> String {
        match &self.file.plant {
            None => "the plant has the controller's model".to_owned(),
            Some(f) => format!("the simulated plant differs from the controller's model: {}", f.describe()),
        }
    }

    /// The scenario of one run, on a plant with parameters `params` and joint friction `joints`
    /// (see [`Study::plant`] and [`Study::plant_joints`]).
    pub fn scenario<A: Arm<N>>(
        &self,
        c: &ControllerFile,
        case: &CaseFile,
        params: A::Params,
        joints: &[JointFriction; N],
    ) -> Scenario<A::Params, N> {
        Scenario {
            trajectory: self.trajectory.clone(),
            law: self.law::<A>(c),
            friction: joints.map(|j| j.model(case.friction)),
            disturbances: if case.td { vec![Signal::Constant { value: self.td }] } else { vec![] },
            plant: params,
            effort: A::EFFORT,
            initial_error: [0.0; N],
            horizon: self.file.horizon,
            integrator: self.integrator,
            sample_period: self.file.control_period,
            bound: 1e3,
        }
    }

    /// Run every controller on every case; `progress` is called after each run.
    pub fn run<A: Arm<N>>(&self, mut progress: impl FnMut(&str)) -> Result<Vec<RunResult<N>>, StudyError> {
        if A::NAME != self.file.arm {
            return Err(self.field("arm", format!("study is for {:?}, run with {:?}", self.file.arm, A::NAME)));
        }
        let (params, joints) = self.simulated::<A>()?;
        let mut out = Vec::new();
        for c in &self.file.controllers {
            for case in &self.file.cases {
                let name = format!("{}/{}", c.name, case.name);
                let run = sim::simulate::<A, N>(&self.scenario::<A>(c, case, params, &joints))
                    .map_err(|e| StudyError::Run { path: self.path.clone(), run: name.clone(), source: Box::new(e) })?;
                let every = (self.file.norm_sampling / self.file.step).round() as usize;
                let discrete_norm = discrete_norm(&run, every);
                out.push(RunResult { controller: c.clone(), case: case.clone(), run, discrete_norm });
                progress(&name);
            }
        }
        Ok(out)
    }
}

/// sqrt(Σ_k e(t_k)²) over every `every`-th sample.
pub fn discrete_norm<const N: usize>(run: &Run<N>, every: usize) -> [f64; N] {
    core::array::from_fn(|i| run.samples.iter().step_by(every.max(1)).map(|s| s.e[i] * s.e[i]).sum::<f64>().sqrt())
}

/// The disturbance battery of the empirical H∞ check: 21 signals with zero initial error —
/// constants, steps, sinusoids across the closed loop's bandwidth, chirps, seeded random
/// signals, and each friction model with T_d. Amplitudes follow `td`.
pub fn battery<A: Arm<N>, const N: usize>(
    td: [f64; N],
    study: Option<&Study<N>>,
) -> Vec<(String, Vec<Signal<N>>, [Friction; N])> {
    let none = [Friction::None; N];
    let amp = td.map(f64::abs).iter().fold(0.0_f64, |a, b| a.max(*b)).max(1.0);
    let alt: [f64; N] = core::array::from_fn(|i| if i % 2 == 0 { amp } else { -amp });
    let mut v: Vec<(String, Vec<Signal<N>>, [Friction; N])> = vec![
        ("constant T_d".to_owned(), vec![Signal::Constant { value: td }], none),
        ("constant -T_d".to_owned(), vec![Signal::Constant { value: td.map(|x| -x) }], none),
        ("constant alternating".to_owned(), vec![Signal::Constant { value: alt }], none),
    ];
    for t0 in [0.1, 0.5, 1.0] {
        v.push((format!("step at {t0} s"), vec![Signal::Step { t0, value: td }], none));
    }
    for f in [0.3, 1.0, 1.6, 3.0, 10.0] {
        v.push((format!("sinusoid {f} Hz"), vec![Signal::Sinusoid { amplitude: alt, frequency: f, phase: 0.5 }], none));
    }
    v.push(("chirp 0.1-5 Hz".to_owned(), vec![Signal::Chirp { amplitude: alt, f0: 0.1, f1: 5.0, t1: 1.0 }], none));
    v.push(("chirp 5-0.1 Hz".to_owned(), vec![Signal::Chirp { amplitude: alt, f0: 5.0, f1: 0.1, t1: 1.0 }], none));
    for (seed, cutoff) in [(1, 2.0), (2, 5.0), (3, 5.0), (4, 20.0)] {
        v.push((
            format!("random seed {seed}, {cutoff} Hz"),
            vec![Signal::Random(RandomSignal::new(seed, [amp; N], cutoff))],
            none,
        ));
    }
    v.push((
        "T_d + sinusoid 1.6 Hz".to_owned(),
        vec![Signal::Constant { value: td }, Signal::Sinusoid { amplitude: alt, frequency: 1.6, phase: 0.0 }],
        none,
    ));
    for model in [FrictionModel::Coulomb, FrictionModel::Dahl, FrictionModel::Lugre] {
        let friction = match study {
            Some(s) => s.friction_model(model),
            None => default_friction::<A, N>(model),
        };
        v.push((format!("T_d + {}", model.name()), vec![Signal::Constant { value: td }], friction));
    }
    v
}

/// Friction for runs without a study file. Coulomb + viscous takes each joint's values from the
/// arm's URDF (`<dynamics friction damping>`, `Arm::FRICTION` and `Arm::DAMPING`) when it gives
/// any; otherwise, and for the Dahl and LuGre models, which need parameters a URDF does not
/// carry, every joint gets [`GENERIC_FRICTION`].
pub fn default_friction<A: Arm<N>, const N: usize>(model: FrictionModel) -> [Friction; N] {
    default_joints::<A, N>(model).map(|j| j.model(model))
}

/// The joint friction parameters of [`default_friction`].
pub fn default_joints<A: Arm<N>, const N: usize>(model: FrictionModel) -> [JointFriction; N] {
    let from_urdf = model == FrictionModel::Coulomb && A::FRICTION.iter().chain(&A::DAMPING).any(|x| *x > 0.0);
    core::array::from_fn(|i| {
        if from_urdf {
            JointFriction { fc: A::FRICTION[i], sigma1: A::DAMPING[i], ..GENERIC_FRICTION }
        } else {
            GENERIC_FRICTION
        }
    })
}

/// One battery result.
#[derive(Debug, Clone)]
pub struct BatteryResult {
    /// The law, e.g. "computed torque" or "H∞, r = 1e-6".
    pub law: String,
    /// The battery signal's name.
    pub signal: String,
    /// Measured attenuation ‖z‖₂ / ‖w‖₂.
    pub ratio: f64,
    /// The law's certified bound γ*, which `ratio` must not exceed.
    pub gamma: f64,
}

/// Run the battery for computed torque and the H∞ law at each r, on `trajectory`.
pub fn run_battery<A: Arm<N>, const N: usize>(
    trajectory: &Trajectory<N>,
    td: [f64; N],
    rs: &[f64],
    horizon: f64,
    step: f64,
    study: Option<&Study<N>>,
) -> Result<Vec<BatteryResult>, sim::SimError> {
    let mut laws = vec![(Law::ComputedTorque, "computed torque".to_owned(), A::GAMMA_CTC_STAR)];
    for &r in rs {
        laws.push((Law::Hinf { r }, format!("H∞, r = {r:e}"), A::gamma_star_at(r)));
    }
    let mut out = Vec::new();
    for (law, name, gamma) in &laws {
        for (signal, disturbances, friction) in battery::<A, N>(td, study) {
            let s = Scenario {
                trajectory: trajectory.clone(),
                law: *law,
                friction,
                disturbances,
                plant: A::NOMINAL,
                effort: A::EFFORT,
                initial_error: [0.0; N],
                horizon,
                integrator: Integrator::Rk4 { h: step },
                sample_period: None,
                bound: 1e3,
            };
            let run = sim::simulate::<A, N>(&s)?;
            out.push(BatteryResult { law: name.clone(), signal, ratio: run.metrics.attenuation(), gamma: *gamma });
        }
    }
    Ok(out)
}

/// Metrics of a run, rounded for snapshots.
pub fn rounded<const N: usize>(m: &Metrics<N>, digits: usize) -> String {
    // Values below 1e-6 (round-off and integration noise of the exact-model runs) print as 0,
    // so that the snapshot of the study's metrics does not depend on the platform's last bits.
    metrics_text(m, digits, 1e-6)
}

/// The metrics on one line in scientific notation, every value as computed (`hinfgen run`).
#[must_use]
pub fn metrics_line<const N: usize>(m: &Metrics<N>, digits: usize) -> String {
    metrics_text(m, digits, 0.0)
}

fn metrics_text<const N: usize>(m: &Metrics<N>, digits: usize, zero_below: f64) -> String {
    let one = |x: f64| if x.abs() < zero_below { "0".to_owned() } else { format!("{x:.digits$e}") };
    let f = |v: &[f64]| v.iter().map(|x| one(*x)).collect::<Vec<_>>().join(", ");
    format!(
        "max|e| [{}] max|ed| [{}] L2 [{}] rms [{}] peak|tau| [{}] ratio {}",
        f(&m.max_e),
        f(&m.max_ed),
        f(&m.l2_e),
        f(&m.rms_e),
        f(&m.peak_tau),
        one(m.attenuation())
    )
}
