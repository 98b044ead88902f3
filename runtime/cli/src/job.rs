//! A study file into its report folder: the whole of `hinfgen study`, as one library call, so
//! that the CLI and the Python binding (`hinfgen.run_study`) write the same folder through the
//! same code.

use std::path::Path;

use hinfgen_sim::Arm;
use hinfgen_sim::dispatch::ArmVisitor;
use hinfgen_study::sweep::FlatOutcomes;
use hinfgen_study::{self as study, Progress, RunOptions, Study, SweepSource};

use crate::{Entry, output};

/// Run the study file `file`, for its arm among `arms`, with the designs of the IR folder `ir`
/// and write its report folder `out` (report.md, figures, CSV), replaced as a whole. Returns the summary lines the
/// CLI prints (one per run, the battery's worst ratio, the report's path); the error is the
/// CLI's one-line message, without its `error: ` prefix.
pub fn run_study_to_folder(
    arms: &[&Entry],
    file: &Path,
    ir: &Path,
    out: &Path,
    options: &RunOptions,
    progress: &dyn Progress,
) -> Result<Vec<String>, String> {
    report(arms, file, ir, out, options, progress, None)
}

/// [`run_study_to_folder`] with the sweep's outcomes given (every sample's, merged from the shards
/// a cluster ran): the report is the one the sweep run here writes.
pub fn run_study_with_outcomes_to_folder(
    arms: &[&Entry],
    file: &Path,
    ir: &Path,
    out: &Path,
    options: &RunOptions,
    progress: &dyn Progress,
    given: &FlatOutcomes,
) -> Result<Vec<String>, String> {
    report(arms, file, ir, out, options, progress, Some(given))
}

fn report(
    arms: &[&Entry],
    file: &Path,
    ir: &Path,
    out: &Path,
    options: &RunOptions,
    progress: &dyn Progress,
    given: Option<&FlatOutcomes>,
) -> Result<Vec<String>, String> {
    match dispatch(arms, file, ir, options, progress, Action::Report { out, given })? {
        Done::Lines(lines) => Ok(lines),
        _ => unreachable!("a report job returns its lines"),
    }
}

/// What a study's sweep is: its arm, joints, samples and controller/case pairs.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SweepPlan {
    /// The study's arm.
    pub arm: String,
    /// The arm's joints.
    pub n: usize,
    /// The samples the sweep runs.
    pub samples: usize,
    /// The controller/case pairs each sample runs, as `(controller, case)`.
    pub runs: Vec<(String, String)>,
    /// The compiled arm's model hash.
    pub model_hash: String,
}

/// The sweep of study `file` with `options` (its samples), validated; an error for a study
/// without an `[uncertainty]` table.
pub fn sweep_plan(arms: &[&Entry], file: &Path, ir: &Path, options: &RunOptions) -> Result<SweepPlan, String> {
    match dispatch(arms, file, ir, options, &study::Quiet, Action::Plan)? {
        Done::Plan(plan) => Ok(plan),
        _ => unreachable!("a plan job returns the plan"),
    }
}

/// Samples `start..stop` of study `file`'s sweep (with `options`' samples), run on `threads`
/// threads: a shard of the sweep, whose outcomes equal those of the same samples in the whole.
pub fn sweep_shard(
    arms: &[&Entry],
    file: &Path,
    ir: &Path,
    options: &RunOptions,
    start: usize,
    stop: usize,
    threads: usize,
) -> Result<FlatOutcomes, String> {
    match dispatch(arms, file, ir, options, &study::Quiet, Action::Shard { start, stop, threads })? {
        Done::Shard(f) => Ok(f),
        _ => unreachable!("a shard job returns its outcomes"),
    }
}

/// The frozen-configuration linear analysis of study `file` (see [`study::frozen`]), as plain
/// data for the Python binding.
pub fn frozen_analysis(arms: &[&Entry], file: &Path, ir: &Path) -> Result<Vec<FrozenFlat>, String> {
    let options = RunOptions { battery: false, uncertainty: false, samples: None, worst_case: false };
    match dispatch(arms, file, ir, &options, &study::Quiet, Action::Frozen)? {
        Done::Frozen(f) => Ok(f),
        _ => unreachable!("a frozen-analysis job returns the analysis"),
    }
}

/// A matrix as rows.
fn rows(m: &hinfgen_sim::DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows()).map(|i| m.row(i).iter().copied().collect()).collect()
}

/// (re, im) of each complex number.
fn pairs(z: &[hinfgen_sim::linear::C64]) -> Vec<(f64, f64)> {
    z.iter().map(|z| (z.re, z.im)).collect()
}

/// One loop margin as (α, lowest gain, highest gain, phase [deg], ω of the peak [rad/s],
/// classical phase margin [deg] or NaN, its crossover [rad/s] or NaN).
pub type MarginsFlat = [f64; 7];

fn margins(m: &[hinfgen_sim::linear::Margins]) -> Vec<MarginsFlat> {
    m.iter()
        .map(|m| {
            [
                m.alpha,
                m.gain.0,
                m.gain.1,
                m.phase_deg,
                m.omega,
                m.classical_phase_deg.unwrap_or(f64::NAN),
                m.crossover.unwrap_or(f64::NAN),
            ]
        })
        .collect()
}

/// One configuration of [`FrozenFlat`]; matrices as rows.
#[derive(Debug, Clone, PartialEq)]
pub struct FrozenPointFlat {
    /// The instant [s] and the configuration.
    pub t: f64,
    /// The reference configuration.
    pub q: Vec<f64>,
    /// The plant's A, B, the feedback K, the weight W and the auxiliary gain K_u, and r.
    pub a: Vec<Vec<f64>>,
    /// B = [0; M_p⁻¹].
    pub b: Vec<Vec<f64>>,
    /// δτ = K δx.
    pub k: Vec<Vec<f64>>,
    /// W of z = [W x; √r u].
    pub w: Vec<Vec<f64>>,
    /// u = K_u x.
    pub ku: Vec<Vec<f64>>,
    /// The weight of u in z.
    pub r: f64,
    /// Closed-loop poles (re, im).
    pub poles: Vec<(f64, f64)>,
    /// ‖w → W x‖∞ and its frequency (NaN if unstable).
    pub weighted_error: (f64, f64),
    /// ‖w → z‖∞ and its frequency (NaN if unstable).
    pub performance: (f64, f64),
    /// σ_max of w → W x over the analysis's frequencies.
    pub sigma: Vec<f64>,
    /// Each joint's margins.
    pub margins: Vec<MarginsFlat>,
    /// The sampled loop, under `control_period`.
    pub sampled: Option<SampledFlat>,
}

/// The sampled loop of a [`FrozenPointFlat`]; matrices as rows.
#[derive(Debug, Clone, PartialEq)]
pub struct SampledFlat {
    /// Φ = e^(A T).
    pub phi: Vec<Vec<f64>>,
    /// Γ = ∫₀ᵀ e^(A s) ds B.
    pub gamma: Vec<Vec<f64>>,
    /// Poles of Φ + Γ K (re, im).
    pub poles: Vec<(f64, f64)>,
    /// Each joint's margins on the unit circle.
    pub margins: Vec<MarginsFlat>,
}

/// One controller's frozen-configuration analysis on one plant, as plain data.
#[derive(Debug, Clone, PartialEq)]
pub struct FrozenFlat {
    /// The controller's name.
    pub controller: String,
    /// "nominal" or "plant".
    pub plant: String,
    /// γ* of the law.
    pub gamma: f64,
    /// Whether the Jacobians are the generated ones.
    pub generated: bool,
    /// The sampling period of the sampled loop [s].
    pub dt: Option<f64>,
    /// The frequencies of the σ curves [rad/s].
    pub omega: Vec<f64>,
    /// The configurations.
    pub points: Vec<FrozenPointFlat>,
}

impl FrozenFlat {
    fn of<const N: usize>(f: &study::frozen::Frozen<N>) -> FrozenFlat {
        let nan = (f64::NAN, f64::NAN);
        FrozenFlat {
            controller: f.controller.clone(),
            plant: f.plant.key().to_owned(),
            gamma: f.gamma,
            generated: f.generated,
            dt: f.dt,
            omega: f.omega.clone(),
            points: f
                .points
                .iter()
                .map(|p| FrozenPointFlat {
                    t: p.t,
                    q: p.q.to_vec(),
                    a: rows(&p.linear.plant.a),
                    b: rows(&p.linear.plant.b),
                    k: rows(&p.linear.plant.k),
                    w: rows(&p.linear.w),
                    ku: rows(&p.linear.ku),
                    r: p.linear.r,
                    poles: pairs(&p.poles),
                    weighted_error: p.weighted_error.unwrap_or(nan),
                    performance: p.performance.unwrap_or(nan),
                    sigma: p.sigma.clone(),
                    margins: margins(&p.margins),
                    sampled: p.sampled.as_ref().map(|s| SampledFlat {
                        phi: rows(&s.phi),
                        gamma: rows(&s.gamma),
                        poles: pairs(&s.poles),
                        margins: margins(&s.margins),
                    }),
                })
                .collect(),
        }
    }
}

fn dispatch(
    arms: &[&Entry],
    file: &Path,
    ir: &Path,
    options: &RunOptions,
    progress: &dyn Progress,
    action: Action<'_>,
) -> Result<Done, String> {
    let f = study::load(file).map_err(|e| e.to_string())?;
    let arm = f.arm.clone();
    let path = file.display().to_string();
    let job = StudyJob { ir, file: f, path: path.clone(), options, progress, action };
    match crate::find(arms, &arm) {
        Some(e) => (e.study)(job),
        None => Err(format!("{path}: arm: unknown arm {arm:?}; generated arms are {}", crate::names(arms))),
    }
}

/// What a [`StudyJob`] does with its study.
enum Action<'a> {
    /// Run it and write its report folder, with the sweep's outcomes given or run here.
    Report { out: &'a Path, given: Option<&'a FlatOutcomes> },
    /// Validate its sweep.
    Plan,
    /// Run samples `start..stop` of its sweep on `threads` threads.
    Shard { start: usize, stop: usize, threads: usize },
    /// Its frozen-configuration linear analysis.
    Frozen,
}

/// What a [`StudyJob`] returns.
pub enum Done {
    /// The summary lines of a report.
    Lines(Vec<String>),
    /// A sweep's plan.
    Plan(SweepPlan),
    /// A shard's outcomes.
    Shard(FlatOutcomes),
    /// The frozen-configuration analysis.
    Frozen(Vec<FrozenFlat>),
}

/// A study to run for one arm (see [`run_study_to_folder`]).
pub struct StudyJob<'a> {
    ir: &'a Path,
    file: study::StudyFile,
    path: String,
    options: &'a RunOptions,
    progress: &'a dyn Progress,
    action: Action<'a>,
}

impl ArmVisitor for StudyJob<'_> {
    type Output = Result<Done, String>;
    fn visit<A: Arm<N>, const N: usize>(self) -> Self::Output {
        let design = study::read_design::<A, N>(self.ir).map_err(|e| e.to_string())?;
        let s = Study::<N>::new(self.file, &self.path).map_err(|e| e.to_string())?.with_design(design);
        let (out, given) = match self.action {
            Action::Report { out, given } => (out, given),
            Action::Frozen => {
                let frozen = study::frozen::frozen_analysis::<A, N>(&s).map_err(|e| e.to_string())?;
                return Ok(Done::Frozen(frozen.iter().map(FrozenFlat::of).collect()));
            }
            Action::Plan | Action::Shard { .. } => {
                let plan = study::sweep_plan::<A, N>(&s, self.options)
                    .map_err(|e| e.to_string())?
                    .ok_or_else(|| format!("{}: has no [uncertainty] table: there is no sweep to run", self.path))?;
                return match self.action {
                    Action::Shard { start, stop, threads } => {
                        if start > stop || stop > plan.samples() {
                            return Err(format!(
                                "{}: samples {start}..{stop} are not within the sweep's 0..{}",
                                self.path,
                                plan.samples()
                            ));
                        }
                        let plant = s.plant::<A>().map_err(|e| e.to_string())?;
                        let pool = rayon::ThreadPoolBuilder::new()
                            .num_threads(threads.max(1))
                            .build()
                            .map_err(|e| format!("cannot start {threads} threads: {e}"))?;
                        let per_sample = pool.install(|| plan.run_range::<A>(&s, &plant, start..stop, &|| {}));
                        Ok(Done::Shard(FlatOutcomes::of(start, &per_sample, plan.run_names().len())))
                    }
                    _ => Ok(Done::Plan(SweepPlan {
                        arm: A::NAME.to_owned(),
                        n: N,
                        samples: plan.samples(),
                        runs: plan.run_names(),
                        model_hash: A::MODEL_HASH.to_owned(),
                    })),
                };
            }
        };
        output::check_out(out)?;
        let source = given.map_or(SweepSource::Run, SweepSource::Given);
        let results =
            study::run_study_with::<A, N>(&s, self.options, self.progress, source).map_err(|e| e.to_string())?;
        output::write_folder(out, |dir| hinfgen_report::write_study::<A, N>(&s, &results, dir))?;
        let mut lines = Vec::new();
        if let Some(sweep) = &results.sweep {
            for r in &sweep.runs {
                let sum = r.summary();
                let p95: Vec<String> = sum.max_e.iter().map(|v| format!("{:.3e}", v[2])).collect();
                lines.push(format!(
                    "{:>14} {:>18}: p95 max|e| [{}], failed {:.1} %, saturated {:.1} %",
                    r.controller.name,
                    r.case.name,
                    p95.join(", "),
                    100.0 * sum.failed,
                    100.0 * sum.saturated
                ));
            }
        }
        for r in &results.runs {
            lines.push(format!("{:>14} {:>18}: {}", r.controller.name, r.case.name, study::rounded(&r.run.metrics, 4)));
        }
        let worst = results.battery.iter().max_by(|a, b| (a.ratio / a.gamma).total_cmp(&(b.ratio / b.gamma)));
        if let Some(worst) = worst {
            lines.push(format!(
                "battery: worst ratio/γ* = {:.3} ({}, {})",
                worst.ratio / worst.gamma,
                worst.law,
                worst.signal
            ));
        }
        lines.push(format!("wrote {}", out.join("report.md").display()));
        Ok(Done::Lines(lines))
    }
}

/// The study job of arm `A`, for its [`Entry`].
pub(crate) fn visit_study<A: Arm<N>, const N: usize>(job: StudyJob<'_>) -> Result<Done, String> {
    job.visit::<A, N>()
}
