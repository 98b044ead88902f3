//! The `hinfgen` command line: run the paper's study, single runs, and model evaluations.
//!
//! The commands are generic over the arm. Each arm's [`Entry`] holds them instantiated for that
//! arm; the entries are compiled one crate per arm (`runtime/entries`, generated from the IR),
//! so a changed arm recompiles its own entry and nothing of this crate. The `hinfgen` binary
//! passes them to [`main`].

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use hinfgen_sim::disturbance::Signal;
use hinfgen_sim::simulate::{self as sim, HardStops, Integrator, Limits, Scenario};
use hinfgen_sim::{Arm, ParamSet, dispatch::ArmVisitor};
use hinfgen_study::plant::{FRICTION_NAMES, FieldError, LinkValue, PayloadFile, Plant, PlantFile};
use hinfgen_study::{self as study, FrictionModel, IntegratorKind, LawKind, Progress, RunOptions, Study};

pub mod job;
pub mod output;

/// `println!` that ends the program quietly when stdout is closed (`hinfgen run ... | head`),
/// instead of panicking on the broken pipe.
macro_rules! say {
    ($($arg:tt)*) => {
        say(format_args!($($arg)*))
    };
}

fn say(args: std::fmt::Arguments<'_>) {
    use std::io::Write;
    if let Err(e) = writeln!(std::io::stdout().lock(), "{args}") {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("error: cannot write to standard output: {e}");
        std::process::exit(1);
    }
}

/// The study `hinfgen run` takes its trajectory, friction and T_d from when --study is not given.
const DEFAULT_STUDY: &str = "design/studies/paper.toml";
use hinfgen_sim::trajectory::Trajectory;

#[derive(Parser)]
#[command(name = "hinfgen", version, about = "Robust tracking controllers for robot arms: simulate, study, evaluate")]
struct Cli {
    /// The folder of the arms' IR, where the controller designs are read from (the laws take
    /// the design at run time; the model must be the compiled one).
    #[arg(long, global = true, default_value = "design/ir")]
    ir: PathBuf,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a study file and write its report (report.md, figures, CSV).
    Study {
        /// The study file, e.g. design/studies/paper.toml.
        file: PathBuf,
        /// Output directory.
        #[arg(long, default_value = "report")]
        out: PathBuf,
        /// Skip the empirical H∞ battery.
        #[arg(long)]
        no_battery: bool,
        /// Skip the Monte Carlo sweep of the study's `[uncertainty]` table.
        #[arg(long)]
        no_uncertainty: bool,
        /// Run the `[uncertainty]` sweep with this many samples instead of the file's.
        #[arg(long)]
        samples: Option<usize>,
        /// Skip the search for the worst plant of the `[uncertainty]` table's `worst_case`.
        #[arg(long)]
        no_worst_case: bool,
    },
    /// Simulate one run and print its metrics.
    Run(Box<RunArgs>),
    /// Print M, C, G and the controllers' torques at one state as JSON.
    Eval(EvalArgs),
    /// List the generated arms.
    Arms,
}

#[derive(clap::Args)]
struct RunArgs {
    /// The generated arm (`hinfgen arms` lists them).
    #[arg(long)]
    arm: String,
    /// The control law: computed torque (eq. 7) or the H∞ law (eq. 9).
    #[arg(long, value_enum, default_value = "hinf")]
    controller: LawKind,
    /// Control weight r of the H∞ law, dimensionless (default: the designed r).
    #[arg(long, allow_negative_numbers = true)]
    r: Option<f64>,
    /// Joint friction model, with the study's parameters (or the paper's joint-1 values).
    #[arg(long, value_enum, default_value = "none")]
    friction: FrictionModel,
    /// Constant disturbance T_d [N m], comma-separated (default: the study's T_d for its arm, else 0;
    /// 0 when --disturbance-csv gives the disturbance).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    td: Option<Vec<f64>>,
    /// Replay a disturbance time series: CSV rows t [s], w1..wN [N m].
    #[arg(long)]
    disturbance_csv: Option<PathBuf>,
    /// Trajectory, friction parameters and T_d come from this study, which must be for --arm
    /// (default: design/studies/paper.toml when --arm is its arm).
    #[arg(long)]
    study: Option<PathBuf>,
    /// Simulated time [s].
    #[arg(long, default_value_t = 2.0, allow_negative_numbers = true)]
    horizon: f64,
    /// Integrator step (RK4) or output step (Dormand–Prince) [s].
    #[arg(long, default_value_t = 1e-4, allow_negative_numbers = true)]
    step: f64,
    /// The integrator.
    #[arg(long, value_enum, default_value = "rk4")]
    integrator: IntegratorKind,
    /// Sample the controller at this period [s] with zero-order hold (default: continuous).
    #[arg(long, allow_negative_numbers = true)]
    control_period: Option<f64>,
    /// Scale a plant parameter per link, NAME=f1,f2,... (dimensionless factors; repeatable): the
    /// simulated arm differs from the controller's model. NAME is one of the arm's parameters
    /// (`hinfgen run --arm A --plant-scale x=1` lists them).
    #[arg(long, value_name = "NAME=F1,F2,...", allow_hyphen_values = true)]
    plant_scale: Vec<String>,
    /// Set a plant parameter on every link, NAME=v1,v2,... in the parameter's unit (mass [kg],
    /// length and com [m], inertia [kg m²]); vector parameters list every link's block in turn
    /// (repeatable).
    #[arg(long, value_name = "NAME=V1,V2,...", allow_hyphen_values = true)]
    plant_set: Vec<String>,
    /// A payload on the last link, unknown to the controller [kg].
    #[arg(long, allow_negative_numbers = true)]
    payload_mass: Option<f64>,
    /// The payload's centre of mass in the last joint's frame, x,y,z [m] (planar arms: x along
    /// the last link from its joint, y = z = 0; default: [0, 0, 0]).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    payload_com: Option<Vec<f64>>,
    /// The payload's inertia about its centre of mass, xx,yy,zz,xy,xz,yz [kg m²] (default: 0).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    payload_inertia: Option<Vec<f64>>,
    /// A plant friction parameter per joint, NAME=v1,v2,... replacing the study's (repeatable):
    /// sigma0 [N m/rad], sigma1 [N m s/rad], sigma2 [N m s/rad], fc [N m], fs [N m], vs [rad/s].
    #[arg(long, value_name = "NAME=V1,V2,...", allow_hyphen_values = true)]
    plant_friction: Vec<String>,
    /// Model the joints' position limits as hard stops in the plant: stiff spring–dampers that
    /// hold each joint's effort within a degree past its limit (default: the study's `hard_stops`).
    #[arg(long)]
    hard_stops: bool,
    /// Write the time series here.
    #[arg(long)]
    csv: Option<PathBuf>,
    /// Time the run this many times and print the median wall time and the final state.
    #[arg(long)]
    repeat: Option<usize>,
    /// Run sample K of the --study's `[uncertainty]` sweep again (counted from 0, as its report
    /// numbers them: its factors, from the same seed stream), for every swept controller and case.
    #[arg(long, value_name = "K")]
    sample: Option<usize>,
    /// Run the worst plant of the --study's `worst_case` search again, per swept controller and
    /// case (the sweep and the search run first, as `hinfgen study` runs them).
    #[arg(long)]
    worst: bool,
    /// With --sample or --worst: write every run's CSV (csv/) and figures (figures/) into this folder.
    #[arg(long)]
    out: Option<PathBuf>,
}

#[derive(clap::Args)]
struct EvalArgs {
    /// The generated arm (`hinfgen arms` lists them).
    #[arg(long)]
    arm: String,
    /// Joint angles [rad], comma-separated.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, required = true)]
    q: Vec<f64>,
    /// Joint velocities [rad/s] (default 0).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    qd: Option<Vec<f64>>,
    /// Reference angles for the controllers [rad] (default: q).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    q_ref: Option<Vec<f64>>,
    /// Reference velocities [rad/s] (default: qd).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    qd_ref: Option<Vec<f64>>,
    /// Reference accelerations [rad/s^2] (default: 0).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    qdd_ref: Option<Vec<f64>>,
}

fn vector<const N: usize>(flag: &str, v: &[f64]) -> Result<[f64; N], String> {
    if v.len() != N {
        return Err(format!("--{flag}: expected {N} comma-separated values for this arm, got {}", v.len()));
    }
    if let Some(i) = v.iter().position(|x| !x.is_finite()) {
        return Err(format!("--{flag}: value {} is {}; values must be finite", i + 1, v[i]));
    }
    Ok(core::array::from_fn(|i| v[i]))
}

/// The console's progress of a study: a bar for the runs and one for the sweep's samples.
#[derive(Default)]
struct Bars(std::sync::Mutex<Option<indicatif::ProgressBar>>);

impl Bars {
    fn start(&self, len: usize, template: &str) {
        let bar = indicatif::ProgressBar::new(len as u64);
        if let Ok(style) = indicatif::ProgressStyle::with_template(template) {
            bar.set_style(style);
        }
        *self.0.lock().unwrap_or_else(std::sync::PoisonError::into_inner) = Some(bar);
    }

    fn bar(&self) -> Option<indicatif::ProgressBar> {
        self.0.lock().unwrap_or_else(std::sync::PoisonError::into_inner).clone()
    }

    fn finish(&self) {
        if let Some(bar) = self.0.lock().unwrap_or_else(std::sync::PoisonError::into_inner).take() {
            bar.finish_and_clear();
        }
    }
}

impl Progress for Bars {
    fn runs_started(&self, total: usize) {
        self.start(total, "{bar:30} {pos}/{len} runs {msg}");
    }
    fn run_done(&self, name: &str) {
        if let Some(bar) = self.bar() {
            bar.set_message(name.to_owned());
            bar.inc(1);
        }
    }
    fn runs_finished(&self) {
        self.finish();
    }
    fn battery_started(&self, laws: usize, signals: usize) {
        eprintln!("running the H∞ battery ({laws} laws x {signals} signals)...");
    }
    fn sweep_started(&self, samples: usize) {
        self.start(samples, "{bar:30} {pos}/{len} plants, {per_sec}, eta {eta}");
    }
    fn sample_done(&self) {
        if let Some(bar) = self.bar() {
            bar.inc(1);
        }
    }
    fn sweep_finished(&self, samples: usize, runs: usize, seconds: f64, threads: usize) {
        self.finish();
        eprintln!("swept {samples} plants x {runs} runs in {seconds:.1} s on {threads} threads");
    }
    fn worst_started(&self, pairs: usize, simulations: usize) {
        self.start(simulations, "{bar:30} {pos}/{len} worst-case simulations over {msg}, {per_sec}, eta {eta}");
        if let Some(bar) = self.bar() {
            bar.set_message(format!("{pairs} runs"));
        }
    }
    fn worst_simulation_done(&self) {
        if let Some(bar) = self.bar() {
            bar.inc(1);
        }
    }
    fn worst_finished(&self, simulations: usize, seconds: f64) {
        self.finish();
        eprintln!("searched the worst plant in {simulations} simulations in {seconds:.1} s");
    }
}

/// `hinfgen run`: its flags and the IR folder.
pub struct RunJob(RunArgs, PathBuf);

impl ArmVisitor for RunJob {
    type Output = Result<(), String>;
    fn visit<A: Arm<N>, const N: usize>(self) -> Self::Output {
        let a = self.0;
        let design = study::read_design::<A, N>(&self.1).map_err(|e| e.to_string())?;
        let st = match &a.study {
            Some(path) => {
                let f = study::load(path).map_err(|e| e.to_string())?;
                if f.arm != A::NAME {
                    return Err(format!(
                        "{}: arm: the study is for {:?}, not for --arm {}",
                        path.display(),
                        f.arm,
                        A::NAME
                    ));
                }
                Some(Study::<N>::new(f, &path.display().to_string()).map_err(|e| e.to_string())?)
            }
            None => {
                let path = Path::new(DEFAULT_STUDY);
                let f = study::load(path).map_err(|e| e.to_string())?;
                match f.arm == A::NAME {
                    true => Some(Study::<N>::new(f, DEFAULT_STUDY).map_err(|e| e.to_string())?),
                    false => None,
                }
            }
        };
        if a.sample.is_some() || a.worst || a.out.is_some() {
            return rerun::<A, N>(&a, st.map(|s| s.with_design(design)));
        }
        let limits = Limits::<N>::of::<A>();
        let (trajectory, default_td) = match &st {
            Some(s) => (s.trajectory.clone(), s.td),
            None => {
                // Inside the joint ranges: from 0 (or the nearest point a tenth of the range
                // inside) by 0.5 rad, away from the nearer limit.
                let q0 = limits.inside();
                (Trajectory::Cubic { q0, qf: limits.move_from(&q0, 0.5), tf: 1.0 }, [0.0; N])
            }
        };
        if let Some(s) = &st {
            s.check_limits::<A>().map_err(|e| e.to_string())?;
            s.plant::<A>().map_err(|e| e.to_string())?;
        }
        let plant_file = plant_flags::<A::Params, N>(&a, st.as_ref().and_then(|s| s.file.plant.clone()))?;
        let plant = Plant::new(&plant_file, A::NOMINAL, N).map_err(|e| flag_error(&e))?;
        let params = plant.simulated().map_err(|e| flag_error(&e))?;
        let mut joints = match &st {
            Some(s) => s.joints(),
            None => study::default_joints::<A, N>(a.friction),
        };
        plant.friction.apply(&mut joints);
        let friction = joints.map(|j| a.friction.of(&j));
        let td = match (&a.td, &a.disturbance_csv) {
            (Some(v), _) => vector::<N>("td", v)?,
            (None, Some(_)) => [0.0; N],
            (None, None) => default_td,
        };
        let mut disturbances = vec![Signal::Constant { value: td }];
        if let Some(p) = &a.disturbance_csv {
            disturbances
                .push(Signal::Series(study::read_series::<N>(&p.display().to_string()).map_err(|e| e.to_string())?));
        }
        if let Some(r) = a.r
            && !(1e-12..=1e12).contains(&r)
        {
            return Err(format!("--r: must be in [1e-12, 1e12] (the arm files' range of controller.r), got {r:e}"));
        }
        if a.r.is_some() && !a.controller.takes_weight() {
            return Err("--r: only allowed with --controller hinf".to_owned());
        }
        let law = a.controller.law(a.r, design.r());
        for (flag, x) in [("horizon", a.horizon), ("step", a.step)] {
            if !(x.is_finite() && x > 0.0) {
                return Err(format!("--{flag}: must be finite and > 0 [s], got {x}"));
            }
        }
        sim::recorded_samples::<N>(a.horizon, a.step).map_err(|m| format!("--step, --horizon: {m}"))?;
        if let Some(p) = a.control_period
            && !(p.is_finite() && p >= a.step)
        {
            return Err(format!("--control-period: must be finite and >= --step ({} s) [s], got {p}", a.step));
        }
        if a.integrator == IntegratorKind::Rk4
            && let Some(t) = trajectory.off_grid(a.step)
        {
            return Err(format!(
                "--step: RK4 needs the trajectory's breakpoint t = {t} s to be a whole number of steps, got {} s",
                a.step
            ));
        }
        if sim::whole_steps(a.horizon, a.step).is_none() {
            return Err(format!(
                "--horizon: must be a whole number of steps (--step {} s), got {} s",
                a.step, a.horizon
            ));
        }
        if trajectory.end_time() > a.horizon {
            return Err(format!(
                "--horizon: must be >= the trajectory's end t = {} s, got {} s",
                trajectory.end_time(),
                a.horizon
            ));
        }
        let integrator = match a.integrator {
            IntegratorKind::Rk4 => Integrator::Rk4 { h: a.step },
            IntegratorKind::DormandPrince => Integrator::DormandPrince { rtol: 1e-8, atol: 1e-10, h: a.step },
        };
        let trajectory0 = trajectory.at(0.0).q;
        let s = Scenario {
            trajectory,
            law,
            design: design.clone(),
            precision: hinfgen_sim::Precision::F64,
            friction,
            disturbances,
            plant: params,
            effort: st.as_ref().map_or(A::EFFORT, Study::effort::<A>),
            initial_error: [0.0; N],
            horizon: a.horizon,
            integrator,
            sample_period: a.control_period,
            bound: 1e3,
            limits,
            hard_stops: (a.hard_stops || st.as_ref().is_some_and(|s| s.file.hard_stops))
                .then(|| HardStops::for_arm::<A>(&trajectory0)),
        };
        let (law_text, gamma) = (law.label(), law.certified_gamma(&design));
        let source = match (&st, &a.study) {
            (Some(_), Some(p)) => p.display().to_string(),
            (Some(_), None) => DEFAULT_STUDY.to_owned(),
            (None, _) => "none (a cubic of 0.5 rad per joint in 1 s, inside the joint ranges)".to_owned(),
        };
        let sampling = match a.control_period {
            Some(p) => format!("zero-order hold every {p:e} s"),
            None => "continuous".to_owned(),
        };
        say!("arm {} ({N} joints), law {law_text}, certified γ* = {gamma:.6e} (nominal plant)", A::NAME);
        say!("trajectory: {}", s.trajectory);
        say!(
            "study {source}; T_d = {td:?} N m{}; friction {}; plant: {}; {} at {:e} s for {} s; controller {sampling}",
            a.disturbance_csv.as_ref().map(|p| format!(" + {}", p.display())).unwrap_or_default(),
            a.friction.name(),
            plant_file.describe(),
            a.integrator,
            a.step,
            a.horizon
        );
        let run = sim::simulate::<A, N>(&s).map_err(|e| match &a.disturbance_csv {
            Some(csv) => format!("{e} (the disturbance includes {})", csv.display()),
            None => e.to_string(),
        })?;
        say!("{} {}: {}", A::NAME, a.friction.name(), study::metrics_line(&run.metrics, 6));
        if limits.any_position() || limits.velocity.iter().any(|v| v.is_finite()) {
            let share = |v: &[f64; N]| v.iter().map(|x| format!("{:.1}", 100.0 * x)).collect::<Vec<_>>().join(", ");
            say!(
                "time outside the position range [%]: [{}]; over the velocity limit [%]: [{}]; hard stops {}",
                share(&run.metrics.outside_range),
                share(&run.metrics.over_velocity),
                if s.hard_stops.is_some() { "on" } else { "off" }
            );
        }
        say!("attenuation ‖z‖₂/‖w‖₂ = {:.6e} against γ* = {gamma:.6e}", run.metrics.attenuation());
        if let Some(n) = a.repeat {
            let mut times: Vec<f64> = (0..n.max(1))
                .map(|_| {
                    let t0 = std::time::Instant::now();
                    let r = sim::simulate::<A, N>(&s);
                    let dt = t0.elapsed().as_secs_f64();
                    drop(std::hint::black_box(r));
                    dt
                })
                .collect();
            times.sort_by(f64::total_cmp);
            let last = run.samples.last().ok_or("no samples")?;
            say!(
                "median wall time per run: {:.6e} s over {} runs, {} steps",
                times[times.len() / 2],
                times.len(),
                run.steps
            );
            say!("final q: {}", last.q.iter().map(|x| format!("{x:.17e}")).collect::<Vec<_>>().join(","));
        }
        if let Some(p) = a.csv {
            // Written beside the target and renamed into place: a failed write leaves no half file.
            let tmp = p.with_file_name(format!(
                ".{}.tmp-{}",
                p.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default(),
                std::process::id()
            ));
            let written = std::fs::File::create(&tmp).and_then(|f| {
                use std::io::Write as _;
                let mut w = std::io::BufWriter::new(f);
                sim::write_csv(&run.samples, &hinfgen_sim::arm::joint_names::<A, N>(), &mut w)?;
                w.flush()?;
                std::fs::rename(&tmp, &p)
            });
            if let Err(e) = written {
                let _ = std::fs::remove_file(&tmp);
                return Err(format!("--csv {}: {e}", p.display()));
            }
            say!("wrote {}", p.display());
        }
        Ok(())
    }
}

/// `hinfgen run --study S --sample K` and `--worst`: the sweep's plant run again for every swept
/// controller and case, their metrics printed, and with `--out` their CSV and figures written.
fn rerun<A: Arm<N>, const N: usize>(a: &RunArgs, st: Option<Study<N>>) -> Result<(), String> {
    let flag = match (a.sample, a.worst) {
        (Some(_), true) => {
            return Err(
                "--sample, --worst: give one of them (--sample K runs sample K again, --worst the worst plant \
                        found)"
                    .to_owned(),
            );
        }
        (Some(k), false) => (format!("--sample {k}"), study::Rerun::Sample(k)),
        (None, true) => ("--worst".to_owned(), study::Rerun::Worst),
        (None, false) => return Err("--out: only with --sample K or --worst (--csv writes a run's time series)".into()),
    };
    let Some(s) = st.filter(|_| a.study.is_some()) else {
        return Err(format!("{}: needs --study, a study file with an [uncertainty] table", flag.0));
    };
    let found = study::rerun::<A, N>(&s, flag.1, &Bars::default()).map_err(|e| format!("{}: {e}", flag.0))?;
    for (factors, r) in &found {
        let shown: Vec<String> = factors.iter().map(|(n, x)| format!("{n} × {x}")).collect();
        say!("{}/{} on {}: {}", r.controller.name, r.case.name, flag.0, shown.join(", "));
        say!("  {}", study::metrics_line(&r.run.metrics, 6));
    }
    if let Some(out) = &a.out {
        let runs: Vec<study::RunResult<N>> = found.into_iter().map(|(_, r)| r).collect();
        hinfgen_report::write_runs::<A, N>(&s, &runs, out)?;
        say!("wrote {} (csv/, figures/)", out.display());
    }
    Ok(())
}

/// `NAME=v1,v2,...` of a plant flag.
fn assignment(flag: &str, text: &str) -> Result<(String, Vec<f64>), String> {
    let (name, values) =
        text.split_once('=').ok_or_else(|| format!("--{flag}: expected NAME=V1,V2,..., got {text:?}"))?;
    let name = name.trim();
    let v = values
        .split(',')
        .map(|x| x.trim().parse::<f64>().map_err(|_| format!("--{flag} {name}: {x:?} is not a number")))
        .collect::<Result<Vec<_>, _>>()?;
    Ok((name.to_owned(), v))
}

/// The plant of `hinfgen run`: the study's `[plant]` table (`base`), with the plant flags
/// replacing its entries.
fn plant_flags<P: ParamSet, const N: usize>(a: &RunArgs, base: Option<PlantFile>) -> Result<PlantFile, String> {
    let mut file = base.unwrap_or_default();
    for text in &a.plant_scale {
        let (name, v) = assignment("plant-scale", text)?;
        file.scale.insert(name, v);
    }
    for text in &a.plant_set {
        let (name, v) = assignment("plant-set", text)?;
        let Some(k) = P::NAMES.iter().position(|n| *n == name) else {
            return Err(format!("--plant-set {name}: unknown parameter; this arm has {}", P::NAMES.join(", ")));
        };
        let size = P::SIZES[k];
        if v.len() != N * size {
            return Err(format!(
                "--plant-set {name}: needs {} values ({size} per link, {N} links), got {}",
                N * size,
                v.len()
            ));
        }
        let links = v
            .chunks(size)
            .map(|c| if size == 1 { LinkValue::Scalar(c[0]) } else { LinkValue::Vector(c.to_vec()) })
            .collect();
        file.set.insert(name, links);
    }
    match (a.payload_mass, &a.payload_com, &a.payload_inertia) {
        (Some(mass), com, inertia) => {
            file.payload =
                Some(PayloadFile { mass, com: com.clone().unwrap_or_else(|| vec![0.0; 3]), inertia: inertia.clone() });
        }
        (None, Some(_), _) => return Err("--payload-com: needs --payload-mass".to_owned()),
        (None, _, Some(_)) => return Err("--payload-inertia: needs --payload-mass".to_owned()),
        (None, None, None) => {}
    }
    if !a.plant_friction.is_empty() {
        let mut f = file.friction.take().unwrap_or_default();
        for text in &a.plant_friction {
            let (name, v) = assignment("plant-friction", text)?;
            let Some(slot) = f.list_mut(&name) else {
                return Err(format!(
                    "--plant-friction {name}: unknown parameter; the friction parameters are {}",
                    FRICTION_NAMES.join(", ")
                ));
            };
            *slot = Some(v);
        }
        file.friction = Some(f);
    }
    Ok(file)
}

/// A plant error, named by the flag that set the field.
fn flag_error(e: &FieldError) -> String {
    let (table, rest) = e.field.split_once('.').unwrap_or((e.field.as_str(), ""));
    let flag = match table {
        "scale" => format!("--plant-scale {rest}"),
        "set" => format!("--plant-set {rest}"),
        "friction" => format!("--plant-friction {rest}"),
        "payload" if rest.is_empty() => "--payload-mass".to_owned(),
        "payload" => format!("--payload-{rest}"),
        _ => e.field.clone(),
    };
    format!("{flag}: {}", e.message)
}

/// `hinfgen eval`: its flags and the IR folder.
pub struct EvalJob(EvalArgs, PathBuf);

impl ArmVisitor for EvalJob {
    type Output = Result<(), String>;
    fn visit<A: Arm<N>, const N: usize>(self) -> Self::Output {
        let a = self.0;
        let design = study::read_design::<A, N>(&self.1).map_err(|e| e.to_string())?;
        let q = vector::<N>("q", &a.q)?;
        Limits::<N>::of::<A>().check(&q).map_err(|e| format!("--q: {e}"))?;
        let qd = match &a.qd {
            Some(v) => vector::<N>("qd", v)?,
            None => [0.0; N],
        };
        Limits::<N>::of::<A>().check_velocity(&qd).map_err(|e| format!("--qd: {e}"))?;
        let q_ref = a.q_ref.as_deref().map_or(Ok(q), |v| vector::<N>("q-ref", v))?;
        let qd_ref = a.qd_ref.as_deref().map_or(Ok(qd), |v| vector::<N>("qd-ref", v))?;
        let qdd_ref = a.qdd_ref.as_deref().map_or(Ok([0.0; N]), |v| vector::<N>("qdd-ref", v))?;
        let e: [f64; N] = core::array::from_fn(|i| q_ref[i] - q[i]);
        let ed: [f64; N] = core::array::from_fn(|i| qd_ref[i] - qd[i]);
        // The inputs this command gives, by the generated functions' input names, flat and
        // column-major as `Function::call` takes them: the state, and the design from the IR.
        let g = &design.gains;
        let column_major = |m: &[[f64; N]; N]| -> Vec<f64> { (0..N * N).map(|k| m[k % N][k / N]).collect() };
        let values: Vec<(&str, Vec<f64>)> = vec![
            ("q", q.to_vec()),
            ("qd", qd.to_vec()),
            ("q_ref", q_ref.to_vec()),
            ("qd_ref", qd_ref.to_vec()),
            ("qdd_ref", qdd_ref.to_vec()),
            ("e", e.to_vec()),
            ("ed", ed.to_vec()),
            ("kp", column_major(&g.kp)),
            ("kv", column_major(&g.kv)),
            ("p21", column_major(&g.p21)),
            ("p22", column_major(&g.p22)),
            ("r", vec![g.r]),
        ];
        let given = |name: &str| -> Option<&[f64]> { values.iter().find(|(k, _)| *k == name).map(|(_, v)| &v[..]) };
        let v = |x: &[f64]| serde_json::json!(x);
        let mut json = serde_json::Map::new();
        json.insert("arm".into(), A::NAME.into());
        for (key, x) in [("q", &q), ("qd", &qd), ("q_ref", &q_ref), ("qd_ref", &qd_ref), ("qdd_ref", &qdd_ref)] {
            json.insert(key.into(), v(x));
        }
        // Every generated function of the arm whose inputs are all given: the ones that need q̈,
        // τ or the runtime parameters (the `*_param` twins) are left out.
        for f in A::FUNCTIONS {
            let Some(inputs) = f.inputs.iter().map(|name| given(name)).collect::<Option<Vec<_>>>() else {
                continue;
            };
            let mut out = vec![0.0; f.output_len];
            (f.call)(&inputs, &mut out);
            // A flat output is column-major (CasADi's layout): an N×N matrix prints row by row.
            let value = match f.output_len {
                1 => out[0].into(),
                len if N > 1 && len == N * N => {
                    serde_json::json!(
                        (0..N).map(|i| (0..N).map(|j| out[j * N + i]).collect()).collect::<Vec<Vec<f64>>>()
                    )
                }
                _ => v(&out),
            };
            json.insert(f.name.into(), value);
        }
        let json = serde_json::Value::Object(json);
        say!("{}", serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?);
        Ok(())
    }
}

/// One arm's commands, instantiated for it: what [`main`] calls once a command names the arm.
pub struct Entry {
    /// The arm's name (its module).
    pub name: &'static str,
    study: fn(job::StudyJob<'_>) -> Result<job::Done, String>,
    run: fn(RunJob) -> Result<(), String>,
    eval: fn(EvalJob) -> Result<(), String>,
}

fn visit<V: ArmVisitor<Output = Result<(), String>>, A: Arm<N>, const N: usize>(job: V) -> Result<(), String> {
    job.visit::<A, N>()
}

/// The entry of arm `A`. Evaluated in a `static` of the arm's own crate, so that the commands
/// are compiled for `A` there.
#[must_use]
pub const fn entry<A: Arm<N>, const N: usize>() -> Entry {
    Entry { name: A::NAME, study: job::visit_study::<A, N>, run: visit::<RunJob, A, N>, eval: visit::<EvalJob, A, N> }
}

fn find<'a>(arms: &[&'a Entry], name: &str) -> Option<&'a Entry> {
    arms.iter().copied().find(|e| e.name == name)
}

fn names(arms: &[&Entry]) -> String {
    arms.iter().map(|e| e.name).collect::<Vec<_>>().join(", ")
}

/// The `hinfgen` command line over the arms `arms`: parses the process's arguments, runs the
/// command and returns its exit status (errors are one line on standard error).
#[must_use]
pub fn main(arms: &[&Entry]) -> ExitCode {
    let unknown_arm = |name: &str| format!("--arm: unknown arm {name:?}; generated arms are {}", names(arms));
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Study { file, out, no_battery, no_uncertainty, samples, no_worst_case } => {
            let options =
                RunOptions { battery: !no_battery, uncertainty: !no_uncertainty, samples, worst_case: !no_worst_case };
            output::on_interrupt_clean_up()
                .and_then(|()| job::run_study_to_folder(arms, &file, &cli.ir, &out, &options, &Bars::default()))
                .map(|lines| lines.iter().for_each(|line| say!("{line}")))
        }
        Command::Run(args) => {
            let arm = args.arm.clone();
            find(arms, &arm).map_or_else(|| Err(unknown_arm(&arm)), |e| (e.run)(RunJob(*args, cli.ir.clone())))
        }
        Command::Eval(args) => {
            let arm = args.arm.clone();
            find(arms, &arm).map_or_else(|| Err(unknown_arm(&arm)), |e| (e.eval)(EvalJob(args, cli.ir.clone())))
        }
        Command::Arms => {
            for e in arms {
                say!("{}", e.name);
            }
            Ok(())
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
