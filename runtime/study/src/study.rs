//! A validated study: the study file checked against an arm, the scenario of each run, and the
//! runs of every controller on every case.

use std::path::Path;

use hinfgen_sim::controller::Overrides;
use hinfgen_sim::disturbance::{RandomSignal, Signal};
use hinfgen_sim::friction::{Friction, JointFriction};
use hinfgen_sim::simulate as sim;
use hinfgen_sim::trajectory::Trajectory;
use hinfgen_sim::{Arm, ControllerDesign, HardStops, Integrator, Law, Limits, Metrics, Run, Scenario};

use crate::error::StudyError;
use crate::load::read_series;
use crate::plant::Plant;
use crate::spec::{
    CaseFile, ControllerFile, FrictionFile, FrictionModel, GainFile, IntegratorKind, PrecisionKind, SignalFile,
    StudyFile, TrajectoryKind,
};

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
    /// The constant disturbance T_d [N m] (zero when the file gives none).
    pub td: [f64; N],
    /// The disturbance signals of each case, in the order of `file.cases` (CSV series read).
    pub signals: Vec<Vec<Signal<N>>>,
    /// The study's torque limits [N m], replacing the arm's; `None`: the arm's.
    pub effort: Option<[f64; N]>,
    /// The friction parameters, checked to have N values each.
    pub friction: FrictionFile,
    /// The integrator the file selects.
    pub integrator: Integrator,
    /// The controller design the laws run with: the arm's IR's (see [`crate::design`]), or
    /// `None` for the design the generated code was built with.
    pub design: Option<ControllerDesign<N>>,
    /// Each controller's design (the study's, or its own redesign), computed once.
    designs: std::sync::OnceLock<Result<Vec<ControllerDesign<N>>, (String, String)>>,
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
        if sim::whole_steps(file.horizon, file.step).is_none() {
            return Err(err(
                "horizon",
                format!("must be a whole number of steps ({} s), got {} s", file.step, file.horizon),
            ));
        }
        if trajectory.end_time() > file.horizon {
            return Err(err(
                "trajectory.tf",
                format!(
                    "the trajectory ends at t = {} s, after the horizon {} s: it must end at or before it",
                    trajectory.end_time(),
                    file.horizon
                ),
            ));
        }
        let td = match &file.disturbance.td {
            Some(v) => vector("disturbance.td", v)?,
            None => [0.0; N],
        };
        let effort = match &file.effort {
            Some(v) => {
                let e = vector("effort", v)?;
                if let Some(x) = e.iter().find(|x| **x <= 0.0) {
                    return Err(err("effort", format!("torque limits must be > 0 [N m], got {x}")));
                }
                Some(e)
            }
            None => None,
        };
        let dir = Path::new(path).parent().unwrap_or(Path::new(""));
        let mut signals = Vec::with_capacity(file.cases.len());
        for (i, case) in file.cases.iter().enumerate() {
            if case.td && file.disturbance.td.is_none() {
                return Err(err(&format!("cases[{i}].td"), "needs the [disturbance] table's td".to_owned()));
            }
            let mut list = Vec::with_capacity(case.disturbance.len());
            for (k, d) in case.disturbance.iter().enumerate() {
                let field = format!("cases[{i}].disturbance[{k}]");
                list.extend(signal::<N>(d, &|name| format!("{field}.{name}"), &vector, &err, dir)?);
            }
            signals.push(list);
        }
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
            if c.precision == PrecisionKind::F32 && c.payload.is_some() {
                return Err(err(
                    &format!("controllers[{i}].precision"),
                    "\"f32\" runs the arm's generated single-precision laws, on the arm's own model; a controller \
                     with a payload runs in \"f64\" only"
                        .to_owned(),
                ));
            }
            if let Some(r) = c.r {
                positive(&format!("controllers[{i}].r"), r)?;
                if !c.law.takes_weight() {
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
        Ok(Study {
            path: path.to_owned(),
            trajectory,
            td,
            signals,
            effort,
            friction,
            integrator,
            file,
            design: None,
            designs: std::sync::OnceLock::new(),
        })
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
        self.joints().map(|j| model.of(&j))
    }

    /// The plant's joint friction parameters: the study's, with `[plant.friction]` replacing them.
    pub fn plant_joints<P>(&self, plant: &Plant<P>) -> [JointFriction; N] {
        let mut joints = self.joints();
        plant.friction.apply(&mut joints);
        joints
    }

    /// The torque limits every run saturates at: the study's `effort`, else the arm's.
    pub fn effort<A: Arm<N>>(&self) -> [f64; N] {
        self.effort.unwrap_or(A::EFFORT)
    }

    /// The disturbance signals of a case: T_d when it acts, then the case's own signals.
    pub fn disturbances(&self, case: &CaseFile) -> Vec<Signal<N>> {
        let mut v = if case.td { vec![Signal::Constant { value: self.td }] } else { vec![] };
        if let Some(k) = self.file.cases.iter().position(|c| c.name == case.name) {
            v.extend(self.signals[k].iter().cloned());
        }
        v
    }

    /// The study with the controller design `design` (an arm's IR's).
    #[must_use]
    pub fn with_design(mut self, design: ControllerDesign<N>) -> Self {
        self.design = Some(design);
        self.designs = std::sync::OnceLock::new();
        self
    }

    /// Every controller's design, in the file's order: the study's design, or for an entry with
    /// `kp`, `kv`, `q` or `w` its redesign (P solved, β* estimated), and for an entry with a
    /// `payload` the model with that payload (β* estimated with its M). Errors name the entry's
    /// field, e.g. `controllers[1].kp`, `controllers[2].payload.mass`.
    pub fn controller_designs<A: Arm<N>>(&self) -> Result<&[ControllerDesign<N>], StudyError> {
        let designs = self.designs.get_or_init(|| {
            let base = self.design::<A>();
            self.file
                .controllers
                .iter()
                .enumerate()
                .map(|(i, c)| {
                    let at = |field: &str| format!("controllers[{i}].{field}");
                    let rows = |field: &str, g: &Option<GainFile>, size: usize| {
                        g.as_ref().map(|g| g.rows(size).map_err(|m| (at(field), m))).transpose()
                    };
                    let o = Overrides {
                        kp: rows("kp", &c.kp, N)?,
                        kv: rows("kv", &c.kv, N)?,
                        q: rows("q", &c.q, 2 * N)?,
                        w: rows("w", &c.w, 2 * N)?,
                        r: None,
                    };
                    let d = base.redesigned::<A>(&o).map_err(|m| match m.split_once(": ") {
                        Some((field, rest)) if ["kp", "kv", "q", "w", "q, w"].contains(&field) => {
                            (field.split(", ").map(&at).collect::<Vec<_>>().join(", "), rest.to_owned())
                        }
                        _ => (at("kp, kv, q, w"), m),
                    })?;
                    let Some(p) = &c.payload else { return Ok(d) };
                    let payload = p.resolve().map_err(|(field, m)| (at(&format!("payload.{field}")), m))?;
                    d.with_payload::<A>(payload).map_err(|m| match m.split_once(": ") {
                        Some((field, rest)) if field.starts_with("payload") => (at(field), rest.to_owned()),
                        Some((field, rest)) => (at(field), rest.to_owned()),
                        None => (at("payload"), m),
                    })
                })
                .collect()
        });
        designs.as_deref().map_err(|(field, message)| self.field(field, message.clone()))
    }

    /// The design of controller entry `c` (see [`Study::controller_designs`]).
    pub fn controller_design<A: Arm<N>>(&self, c: &ControllerFile) -> Result<&ControllerDesign<N>, StudyError> {
        let k = self.file.controllers.iter().position(|x| x.name == c.name).unwrap_or(0);
        Ok(&self.controller_designs::<A>()?[k])
    }

    /// The controller design the study's laws run with for arm `A`.
    pub fn design<A: Arm<N>>(&self) -> ControllerDesign<N> {
        self.design.clone().unwrap_or_else(ControllerDesign::compiled::<A>)
    }

    /// The reference must stay inside arm `A`'s joint ranges and under its velocity limits: an
    /// error names the field (the start, the end or the via point that leaves, or the
    /// trajectory that is too fast), the joint and its range or limit.
    pub fn check_limits<A: Arm<N>>(&self) -> Result<(), StudyError> {
        let limits = Limits::<N>::of::<A>();
        // The given points first (a cubic's or quintic's ends, the via points), so the error names
        // the value the file wrote; then the path between them, which a via-point spline may
        // carry past a limit.
        let points: Vec<(String, f64, [f64; N])> = match &self.trajectory {
            Trajectory::Cubic { q0, qf, tf } | Trajectory::Quintic { q0, qf, tf } => {
                vec![("trajectory.q0_deg".to_owned(), 0.0, *q0), ("trajectory.qf_deg".to_owned(), *tf, *qf)]
            }
            Trajectory::ViaPoints { times, points } => times
                .iter()
                .zip(points)
                .enumerate()
                .map(|(k, (t, p))| (format!("trajectory.points_deg[{k}]"), *t, *p))
                .collect(),
        };
        let outside = points
            .into_iter()
            .find_map(|(field, t, q)| (0..N).find(|&i| !limits.contains(i, q[i])).map(|i| (field, t, i, q[i])))
            .or_else(|| limits.leaves(&self.trajectory).map(|(t, i, q)| ("trajectory".to_owned(), t, i, q)));
        let Some((field, t, i, q)) = outside else {
            let Some((t, i, qd)) = limits.too_fast(&self.trajectory) else { return Ok(()) };
            return Err(self.field(
                "trajectory",
                format!(
                    "joint {} ({}) moves at {} rad/s at t = {t} s, over its velocity limit {} rad/s; give the move \
                     more time (trajectory.tf or the points' times)",
                    i + 1,
                    limits.names[i],
                    round6(qd),
                    limits.velocity[i]
                ),
            ));
        };
        let deg = 180.0 / std::f64::consts::PI;
        Err(self.field(
            &field,
            format!(
                "joint {} ({}) reaches {}° ({q} rad) at t = {t} s, outside its range [{}°, {}°] ([{}, {}] rad)",
                i + 1,
                limits.names[i],
                round6(q * deg),
                round6(limits.lower[i] * deg),
                round6(limits.upper[i] * deg),
                limits.lower[i],
                limits.upper[i]
            ),
        ))
    }

    /// The study's RK4 step must resolve the fastest mode of `law`'s loop with design `d` (at the
    /// design's fastest configurations): beyond RK4's stability region the run would give
    /// numbers, not a simulation. `what` names the law in the error, which names `step`.
    pub fn check_step<A: Arm<N>>(&self, law: Law, d: &ControllerDesign<N>, what: &str) -> Result<(), StudyError> {
        let Integrator::Rk4 { h } = self.integrator else { return Ok(()) };
        let (rate, at) = d
            .fast_at
            .iter()
            .map(|q| (hinfgen_sim::analysis::fastest_rate::<A, N>(law, d, q), q))
            .fold((0.0, None), |best, (r, q)| if r > best.0 { (r, Some(q)) } else { best });
        let reach = hinfgen_sim::analysis::RK4_REACH;
        if h * rate <= reach {
            return Ok(());
        }
        let at = at.map(|q| q.iter().map(|x| format!("{x:.3}")).collect::<Vec<_>>().join(", ")).unwrap_or_default();
        Err(self.field(
            "step",
            format!(
                "RK4 at {h} s is unstable for {what}: its loop's fastest rate is {rate:.3e} 1/s (at q = [{at}]), so \
                 the step must be at most {:.3e} s ({reach} / rate); lower the step, or raise that law's r",
                reach / rate
            ),
        ))
    }

    /// The control law of a controller entry for arm `A` (its r defaults to the design's).
    pub fn law<A: Arm<N>>(&self, c: &ControllerFile) -> Law {
        c.law.law(c.r, self.design.as_ref().map_or(A::DESIGN.r, ControllerDesign::r))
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
    ) -> Result<Scenario<A::Params, N>, StudyError> {
        let design = self.controller_design::<A>(c)?.clone();
        Ok(Scenario {
            trajectory: self.trajectory.clone(),
            law: c.law.law(c.r, design.r()),
            design,
            precision: c.precision.precision(),
            friction: joints.map(|j| case.friction.of(&j)),
            disturbances: self.disturbances(case),
            plant: params,
            effort: self.effort::<A>(),
            initial_error: [0.0; N],
            horizon: self.file.horizon,
            integrator: self.integrator,
            sample_period: self.file.control_period,
            bound: 1e3,
            limits: Limits::of::<A>(),
            hard_stops: self.file.hard_stops.then(|| HardStops::for_arm::<A>(&self.trajectory.at(0.0).q)),
        })
    }

    /// Run every controller on every case; `progress` is called after each run.
    pub fn run<A: Arm<N>>(&self, mut progress: impl FnMut(&str)) -> Result<Vec<RunResult<N>>, StudyError> {
        if A::NAME != self.file.arm {
            return Err(self.field("arm", format!("study is for {:?}, run with {:?}", self.file.arm, A::NAME)));
        }
        self.check_limits::<A>()?;
        for (i, c) in self.file.controllers.iter().enumerate() {
            let d = self.controller_design::<A>(c)?;
            let law = c.law.law(c.r, d.r());
            if let Some(why) = c.precision.precision().unavailable::<A, N>(law, d) {
                return Err(self.field(&format!("controllers[{i}].precision"), why));
            }
            self.check_step::<A>(law, d, &format!("controller {}", c.name))?;
        }
        let (params, joints) = self.simulated::<A>()?;
        let mut out = Vec::new();
        for c in &self.file.controllers {
            for case in &self.file.cases {
                let name = format!("{}/{}", c.name, case.name);
                let run = sim::simulate::<A, N>(&self.scenario::<A>(c, case, params, &joints)?)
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

/// A check of a per-joint list of values (`field`, values) that gives the array.
type PerJoint<'a, const N: usize> = dyn Fn(&str, &[f64]) -> Result<[f64; N], StudyError> + 'a;

/// The simulator's signals of one of a case's `disturbance` entries (a pulse is two steps),
/// checked: `field` names a key of the entry, `vector` checks a per-joint list, `err` makes an
/// error, and a CSV path is relative to `dir`, the study file's folder.
fn signal<const N: usize>(
    d: &SignalFile,
    field: &dyn Fn(&str) -> String,
    vector: &PerJoint<'_, N>,
    err: &dyn Fn(&str, String) -> StudyError,
    dir: &Path,
) -> Result<Vec<Signal<N>>, StudyError> {
    let mut out = Vec::with_capacity(2);
    // `name` of this signal must be finite and > 0 (`strict`) or >= 0, in `unit`.
    let at_least = |name: &str, x: f64, strict: bool, unit: &str| {
        if x.is_finite() && (x > 0.0 || (!strict && x == 0.0)) {
            Ok(x)
        } else {
            let op = if strict { ">" } else { ">=" };
            Err(err(&field(name), format!("must be finite and {op} 0 [{unit}] (a {}), got {x}", d.kind())))
        }
    };
    match d {
        SignalFile::Constant { value } => {
            out.push(Signal::Constant { value: vector(&field("value"), value)? });
        }
        SignalFile::Step { at, value } => {
            let t0 = at_least("at", *at, false, "s")?;
            out.push(Signal::Step { t0, value: vector(&field("value"), value)? });
        }
        SignalFile::Pulse { at, duration, value } => {
            let t0 = at_least("at", *at, false, "s")?;
            let length = at_least("duration", *duration, true, "s")?;
            let value = vector(&field("value"), value)?;
            // A pulse is a step up at `at` and a step down at its end.
            out.push(Signal::Step { t0, value });
            out.push(Signal::Step { t0: t0 + length, value: value.map(|x| -x) });
        }
        SignalFile::Sinusoid { amplitude, frequency, phase } => {
            let frequency = at_least("frequency", *frequency, true, "Hz")?;
            if !phase.is_finite() {
                return Err(err(&field("phase"), format!("must be finite [rad], got {phase}")));
            }
            out.push(Signal::Sinusoid { amplitude: vector(&field("amplitude"), amplitude)?, frequency, phase: *phase });
        }
        SignalFile::Chirp { amplitude, f0, f1, duration } => {
            let f0 = at_least("f0", *f0, false, "Hz")?;
            let f1 = at_least("f1", *f1, false, "Hz")?;
            let t1 = at_least("duration", *duration, true, "s")?;
            out.push(Signal::Chirp { amplitude: vector(&field("amplitude"), amplitude)?, f0, f1, t1 });
        }
        SignalFile::Noise { rms, cutoff, seed } => {
            let rms = vector(&field("rms"), rms)?;
            if let Some(x) = rms.iter().find(|x| **x < 0.0) {
                return Err(err(&field("rms"), format!("must be >= 0 [N m], got {x}")));
            }
            let cutoff = at_least("cutoff", *cutoff, true, "Hz")?;
            out.push(Signal::Random(RandomSignal::new(*seed, rms, cutoff)));
        }
        SignalFile::Csv { path: csv } => {
            let p = dir.join(csv).display().to_string();
            let series = read_series::<N>(&p).map_err(|e| err(&field("path"), e.to_string()))?;
            out.push(Signal::Series(series));
        }
    }
    Ok(out)
}

/// `x` to 6 significant digits, printed plainly (−400, −360, 94.1).
fn round6(x: f64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let scale = 10f64.powi(5 - x.abs().log10().floor() as i32);
    (x * scale).round() / scale
}

/// sqrt(Σ_k e(t_k)²) over every `every`-th sample.
pub fn discrete_norm<const N: usize>(run: &Run<N>, every: usize) -> [f64; N] {
    core::array::from_fn(|i| run.samples.iter().step_by(every.max(1)).map(|s| s.e[i] * s.e[i]).sum::<f64>().sqrt())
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
