//! The `hinfgen` command line: run the paper's study, single runs, and model evaluations.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use hinfgen::Arm;
use hinfgen::dispatch::{ArmVisitor, arm_names, with_arm};
use hinfgen::disturbance::{Series, Signal};
use hinfgen::sim::{self, Integrator, Law, Scenario};
use hinfgen::study::{self, FrictionModel, IntegratorKind, LawKind, Study};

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
use hinfgen::trajectory::Trajectory;

#[derive(Parser)]
#[command(name = "hinfgen", version, about = "Robust tracking controllers for robot arms: simulate, study, evaluate")]
struct Cli {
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
    },
    /// Simulate one run and print its metrics.
    Run(RunArgs),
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
    /// Write the time series here.
    #[arg(long)]
    csv: Option<PathBuf>,
    /// Time the run this many times and print the median wall time and the final state.
    #[arg(long)]
    repeat: Option<usize>,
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
    if v.iter().any(|x| !x.is_finite()) {
        return Err(format!("--{flag}: values must be finite"));
    }
    Ok(core::array::from_fn(|i| v[i]))
}

struct StudyJob {
    file: study::StudyFile,
    path: String,
    out: PathBuf,
    battery: bool,
}

impl ArmVisitor for StudyJob {
    type Output = Result<(), String>;
    fn visit<A: Arm<N>, const N: usize>(self) -> Self::Output {
        let s = Study::<N>::new(self.file, &self.path).map_err(|e| e.to_string())?;
        let total = s.file.controllers.len() * s.file.cases.len();
        let bar = indicatif::ProgressBar::new(total as u64);
        bar.set_style(
            indicatif::ProgressStyle::with_template("{bar:30} {pos}/{len} runs {msg}").map_err(|e| e.to_string())?,
        );
        let runs = s.run::<A>(|name| {
            bar.set_message(name.to_owned());
            bar.inc(1);
        });
        bar.finish_and_clear();
        let runs = runs.map_err(|e| e.to_string())?;
        let battery = match (&s.file.battery, self.battery) {
            (Some(b), true) => {
                eprintln!("running the H∞ battery ({} laws x 21 signals)...", b.r.len() + 1);
                study::run_battery::<A, N>(&s.trajectory, s.td, &b.r, s.file.horizon, s.file.step, Some(&s))
                    .map_err(|e| e.to_string())?
            }
            _ => Vec::new(),
        };
        hinfgen::report::write::<A, N>(&s, &runs, &battery, &self.out)?;
        for r in &runs {
            say!("{:>14} {:>18}: {}", r.controller.name, r.case.name, study::rounded(&r.run.metrics, 4));
        }
        if let Some(worst) = battery.iter().max_by(|a, b| (a.ratio / a.gamma).total_cmp(&(b.ratio / b.gamma))) {
            say!("battery: worst ratio/γ* = {:.3} ({}, {})", worst.ratio / worst.gamma, worst.law, worst.signal);
        }
        say!("wrote {}", self.out.join("report.md").display());
        Ok(())
    }
}

struct RunJob(RunArgs);

impl ArmVisitor for RunJob {
    type Output = Result<(), String>;
    fn visit<A: Arm<N>, const N: usize>(self) -> Self::Output {
        let a = self.0;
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
        let (trajectory, default_td) = match &st {
            Some(s) => (s.trajectory.clone(), s.td),
            None => (Trajectory::Cubic { q0: [0.0; N], qf: [0.5; N], tf: 1.0 }, [0.0; N]),
        };
        let friction = match &st {
            Some(s) => s.friction_model(a.friction),
            None => study::default_friction::<A, N>(a.friction),
        };
        let td = match (&a.td, &a.disturbance_csv) {
            (Some(v), _) => vector::<N>("td", v)?,
            (None, Some(_)) => [0.0; N],
            (None, None) => default_td,
        };
        let mut disturbances = vec![Signal::Constant { value: td }];
        if let Some(p) = &a.disturbance_csv {
            disturbances
                .push(Signal::Series(Series::<N>::read_csv(&p.display().to_string()).map_err(|e| e.to_string())?));
        }
        if let Some(r) = a.r
            && !(r.is_finite() && r > 0.0)
        {
            return Err(format!("--r: must be finite and > 0, got {r}"));
        }
        let law = match a.controller {
            LawKind::Ctc if a.r.is_some() => return Err("--r: only allowed with --controller hinf".to_owned()),
            kind => kind.law(a.r, A::R),
        };
        for (flag, x) in [("horizon", a.horizon), ("step", a.step)] {
            if !(x.is_finite() && x > 0.0) {
                return Err(format!("--{flag}: must be finite and > 0 [s], got {x}"));
            }
        }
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
        let integrator = match a.integrator {
            IntegratorKind::Rk4 => Integrator::Rk4 { h: a.step },
            IntegratorKind::DormandPrince => Integrator::DormandPrince { rtol: 1e-8, atol: 1e-10, h: a.step },
        };
        let s = Scenario {
            trajectory,
            law,
            friction,
            disturbances,
            plant: A::NOMINAL,
            effort: A::EFFORT,
            initial_error: [0.0; N],
            horizon: a.horizon,
            integrator,
            sample_period: a.control_period,
            bound: 1e3,
        };
        let (law_text, gamma) = match law {
            Law::ComputedTorque => ("computed torque".to_owned(), A::GAMMA_CTC_STAR),
            Law::Hinf { r } => (format!("H∞, r = {r:e}"), A::gamma_star_at(r)),
        };
        let source = match (&st, &a.study) {
            (Some(_), Some(p)) => p.display().to_string(),
            (Some(_), None) => DEFAULT_STUDY.to_owned(),
            (None, _) => "none (a cubic from 0 to 0.5 rad in 1 s)".to_owned(),
        };
        let sampling = match a.control_period {
            Some(p) => format!("zero-order hold every {p:e} s"),
            None => "continuous".to_owned(),
        };
        say!("arm {} ({N} joints), law {law_text}, certified γ* = {gamma:.6e} (nominal plant)", A::NAME);
        say!(
            "study {source}; T_d = {td:?} N m{}; friction {}; plant nominal; {} at {:e} s for {} s; controller {sampling}",
            a.disturbance_csv.as_ref().map(|p| format!(" + {}", p.display())).unwrap_or_default(),
            a.friction.name(),
            a.integrator,
            a.step,
            a.horizon
        );
        let run = sim::simulate::<A, N>(&s).map_err(|e| match &a.disturbance_csv {
            Some(csv) => format!("{e} (the disturbance includes {})", csv.display()),
            None => e.to_string(),
        })?;
        say!("{} {}: {}", A::NAME, a.friction.name(), study::metrics_line(&run.metrics, 6));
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
            let f = std::fs::File::create(&p).map_err(|e| format!("{}: {e}", p.display()))?;
            sim::write_csv(&run.samples, &mut std::io::BufWriter::new(f))
                .map_err(|e| format!("{}: {e}", p.display()))?;
            say!("wrote {}", p.display());
        }
        Ok(())
    }
}

struct EvalJob(EvalArgs);

impl ArmVisitor for EvalJob {
    type Output = Result<(), String>;
    fn visit<A: Arm<N>, const N: usize>(self) -> Self::Output {
        let a = self.0;
        let q = vector::<N>("q", &a.q)?;
        let qd = match &a.qd {
            Some(v) => vector::<N>("qd", v)?,
            None => [0.0; N],
        };
        let q_ref = a.q_ref.as_deref().map_or(Ok(q), |v| vector::<N>("q-ref", v))?;
        let qd_ref = a.qd_ref.as_deref().map_or(Ok(qd), |v| vector::<N>("qd-ref", v))?;
        let qdd_ref = a.qdd_ref.as_deref().map_or(Ok([0.0; N]), |v| vector::<N>("qdd-ref", v))?;
        let e: [f64; N] = core::array::from_fn(|i| q_ref[i] - q[i]);
        let ed: [f64; N] = core::array::from_fn(|i| qd_ref[i] - qd[i]);
        let v = |x: [f64; N]| x.to_vec();
        let m = |x: [[f64; N]; N]| x.iter().map(|r| r.to_vec()).collect::<Vec<_>>();
        let json = serde_json::json!({
            "arm": A::NAME,
            "q": v(q), "qd": v(qd), "q_ref": v(q_ref), "qd_ref": v(qd_ref), "qdd_ref": v(qdd_ref),
            "mass_matrix": m(A::mass_matrix(&q)),
            "coriolis_matrix": m(A::coriolis_matrix(&q, &qd)),
            "coriolis_vector": v(A::coriolis_vector(&q, &qd)),
            "gravity": v(A::gravity(&q)),
            "computed_torque": v(A::computed_torque(&q, &qd, &q_ref, &qd_ref, &qdd_ref)),
            "hinf_auxiliary": v(A::hinf_auxiliary(&q, &e, &ed)),
            "hinf_torque": v(A::hinf_torque(&q, &qd, &q_ref, &qd_ref, &qdd_ref)),
            "kinetic_energy": A::kinetic_energy(&q, &qd),
            "potential_energy": A::potential_energy(&q),
        });
        say!("{}", serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?);
        Ok(())
    }
}

fn unknown_arm(name: &str) -> String {
    format!("--arm: unknown arm {name:?}; generated arms are {}", arm_names().join(", "))
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Study { file, out, no_battery } => study::load(&file).map_err(|e| e.to_string()).and_then(|f| {
            let arm = f.arm.clone();
            let path = file.display().to_string();
            with_arm(&arm, StudyJob { file: f, path: path.clone(), out, battery: !no_battery }).unwrap_or_else(|| {
                Err(format!("{path}: arm: unknown arm {arm:?}; generated arms are {}", arm_names().join(", ")))
            })
        }),
        Command::Run(args) => {
            let arm = args.arm.clone();
            with_arm(&arm, RunJob(args)).unwrap_or_else(|| Err(unknown_arm(&arm)))
        }
        Command::Eval(args) => {
            let arm = args.arm.clone();
            with_arm(&arm, EvalJob(args)).unwrap_or_else(|| Err(unknown_arm(&arm)))
        }
        Command::Arms => {
            for a in arm_names() {
                say!("{a}");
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
