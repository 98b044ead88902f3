//! A study end to end, as one library call: the runs, the H∞ battery and the Monte Carlo sweep,
//! returned as data. The CLI, a binding or a cluster worker call [`run_study`] alike; the report
//! crate turns its [`StudyResults`] into report.md.

use hinfgen_sim::{Arm, Law};

use crate::battery::{Battery, BatteryResult, run_battery};
use crate::error::StudyError;
use crate::study::{RunResult, Study};
use crate::sweep::{FlatOutcomes, Sweep, Uncertainty};
use crate::worst::{self, WorstCase};

/// What to run besides the study's runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RunOptions {
    /// Run the empirical H∞ battery when the study has a `[battery]` table.
    pub battery: bool,
    /// Run the Monte Carlo sweep when the study has an `[uncertainty]` table.
    pub uncertainty: bool,
    /// Sweep this many samples instead of the file's.
    pub samples: Option<usize>,
    /// Search the worst plant after the sweep when its table has a `worst_case`.
    pub worst_case: bool,
}

impl Default for RunOptions {
    /// Everything the study file asks for.
    fn default() -> Self {
        RunOptions { battery: true, uncertainty: true, samples: None, worst_case: true }
    }
}

/// Progress of [`run_study`]; every method does nothing unless overridden. `sample_done` is
/// called from the sweep's worker threads.
pub trait Progress: Sync {
    /// The runs begin: `total` controller/case pairs.
    fn runs_started(&self, total: usize) {
        let _ = total;
    }
    /// Run `name` (`controller/case`) finished.
    fn run_done(&self, name: &str) {
        let _ = name;
    }
    /// The runs are done (or one failed).
    fn runs_finished(&self) {}
    /// The battery begins: `laws` laws, each on `signals` disturbance signals.
    fn battery_started(&self, laws: usize, signals: usize) {
        let _ = (laws, signals);
    }
    /// The sweep begins: `samples` plants.
    fn sweep_started(&self, samples: usize) {
        let _ = samples;
    }
    /// One sample of the sweep finished.
    fn sample_done(&self) {}
    /// The sweep is done: `samples` plants × `runs` controller/case pairs in `seconds` of wall
    /// time on `threads` threads.
    fn sweep_finished(&self, samples: usize, runs: usize, seconds: f64, threads: usize) {
        let _ = (samples, runs, seconds, threads);
    }
    /// The worst-case search begins: `pairs` controller/case pairs, at most `simulations` in all.
    fn worst_started(&self, pairs: usize, simulations: usize) {
        let _ = (pairs, simulations);
    }
    /// One simulation of the worst-case search finished (from the search's worker threads).
    fn worst_simulation_done(&self) {}
    /// The search is done: `simulations` run in `seconds` of wall time.
    fn worst_finished(&self, simulations: usize, seconds: f64) {
        let _ = (simulations, seconds);
    }
}

/// Progress that reports nothing.
#[derive(Debug, Clone, Copy, Default)]
pub struct Quiet;

impl Progress for Quiet {}

/// Everything a study produced.
#[derive(Debug, Clone)]
pub struct StudyResults<const N: usize> {
    /// Every controller on every case.
    pub runs: Vec<RunResult<N>>,
    /// The H∞ battery's results; empty when it did not run.
    pub battery: Vec<BatteryResult>,
    /// The Monte Carlo sweep; `None` when it did not run.
    pub sweep: Option<Sweep<N>>,
    /// The worst plant per swept controller and case (`[uncertainty] worst_case`); empty when
    /// no search ran.
    pub worst: Vec<WorstCase<N>>,
}

/// Where the sweep of [`run_study_with`] comes from.
#[derive(Debug, Clone, Copy)]
pub enum SweepSource<'a> {
    /// Run here, on every core.
    Run,
    /// Run elsewhere (a cluster's shards, merged): the outcomes of every sample.
    Given(&'a FlatOutcomes),
}

/// The sweep of study `s` with `options` (its samples), validated: `Ok(None)` when the study has
/// no `[uncertainty]` table or `options` skip it.
pub fn sweep_plan<A: Arm<N>, const N: usize>(
    s: &Study<N>,
    options: &RunOptions,
) -> Result<Option<Uncertainty<N>>, StudyError> {
    match (&s.file.uncertainty, options.uncertainty) {
        (Some(u), true) => {
            let mut u = u.clone();
            if let Some(n) = options.samples {
                u.samples = n;
            }
            Ok(Some(Uncertainty::<N>::new::<A>(s, &u)?))
        }
        _ => Ok(None),
    }
}

/// Run study `s` for arm `A`: every controller on every case, then the battery and the sweep
/// that the study defines and `options` allow.
pub fn run_study<A: Arm<N>, const N: usize>(
    s: &Study<N>,
    options: &RunOptions,
    progress: &dyn Progress,
) -> Result<StudyResults<N>, StudyError> {
    run_study_with::<A, N>(s, options, progress, SweepSource::Run)
}

/// [`run_study`] with the sweep's outcomes from `source`: the report of a sweep run on a cluster
/// is the one of the same sweep run here.
pub fn run_study_with<A: Arm<N>, const N: usize>(
    s: &Study<N>,
    options: &RunOptions,
    progress: &dyn Progress,
    source: SweepSource<'_>,
) -> Result<StudyResults<N>, StudyError> {
    progress.runs_started(s.file.controllers.len() * s.file.cases.len());
    let runs = s.run::<A>(|name| progress.run_done(name));
    progress.runs_finished();
    let runs = runs?;
    let battery = match (&s.file.battery, options.battery) {
        (Some(b), true) => {
            let d = s.design::<A>();
            for law in Law::battery(&b.r) {
                s.check_step::<A>(law, &d, &format!("the H∞ battery's law {}", law.label()))?;
            }
            progress.battery_started(
                Law::battery(&b.r).len(),
                Battery::new::<A>(&s.trajectory, s.td, Some(s)).signals.len(),
            );
            run_battery::<A, N>(&s.design::<A>(), &s.trajectory, s.td, &b.r, s.file.horizon, s.file.step, Some(s))
                .map_err(|source| StudyError::Battery { path: s.path.clone(), source })?
        }
        _ => Vec::new(),
    };
    let plan = sweep_plan::<A, N>(s, options)?;
    let sweep = match (&plan, source) {
        (None, _) => None,
        (Some(plan), SweepSource::Run) => {
            let plant = s.plant::<A>()?;
            progress.sweep_started(plan.samples());
            let t0 = std::time::Instant::now();
            let sweep = plan.run::<A>(s, &plant, &|| progress.sample_done());
            progress.sweep_finished(
                plan.samples(),
                sweep.runs.len(),
                t0.elapsed().as_secs_f64(),
                rayon::current_num_threads(),
            );
            Some(sweep)
        }
        (Some(plan), SweepSource::Given(given)) => {
            let runs = plan.run_names().len();
            if given.start != 0 || given.samples != plan.samples() || given.runs != runs {
                return Err(StudyError::Field {
                    path: s.path.clone(),
                    field: "uncertainty".to_owned(),
                    message: format!(
                        "the given outcomes cover samples {}..{} of {} runs each, not the sweep's 0..{} of {runs}",
                        given.start,
                        given.start + given.samples,
                        given.runs,
                        plan.samples()
                    ),
                });
            }
            let outcomes = given.outcomes::<N>().map_err(|message| StudyError::Field {
                path: s.path.clone(),
                field: "uncertainty".to_owned(),
                message,
            })?;
            Some(plan.assemble(outcomes))
        }
    };
    let worst = match (&plan, &sweep) {
        (Some(plan), Some(sweep)) if options.worst_case && plan.file().worst_case.is_some() => {
            let plant = s.plant::<A>()?;
            let total = worst::total_budget(plan);
            progress.worst_started(sweep.runs.len(), total);
            let t0 = std::time::Instant::now();
            let found = worst::search::<A, N>(plan, s, &plant, sweep, &runs, &|| progress.worst_simulation_done());
            progress.worst_finished(found.iter().map(|w| w.simulations).sum(), t0.elapsed().as_secs_f64());
            found
        }
        _ => Vec::new(),
    };
    Ok(StudyResults { runs, battery, sweep, worst })
}

/// Which plant of a study's sweep [`rerun`] runs again.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rerun {
    /// Sample k of the sweep (counted from 0, as the report numbers them): its factors, from its
    /// own stream of the table's seed.
    Sample(usize),
    /// The worst plant the `worst_case` search found, per controller and case (the sweep and the
    /// search run again first, as the study runs them).
    Worst,
}

/// A plant of the sweep run again: its factors, as `(name[link], factor)`, and the run.
pub type RerunResult<const N: usize> = (Vec<(String, f64)>, RunResult<N>);

/// A plant of study `s`'s sweep run again in full, for every swept controller and case: per
/// pair its factors and its run (every sample, as the study's runs have them). Errors name
/// `uncertainty` when the study has no sweep, `uncertainty.samples` for a sample out of range
/// and `uncertainty.worst_case` for `Worst` without a search.
pub fn rerun<A: Arm<N>, const N: usize>(
    s: &Study<N>,
    which: Rerun,
    progress: &dyn Progress,
) -> Result<Vec<RerunResult<N>>, StudyError> {
    let field =
        |field: &str, message: String| StudyError::Field { path: s.path.clone(), field: field.to_owned(), message };
    let options = RunOptions { battery: false, ..RunOptions::default() };
    let Some(plan) = sweep_plan::<A, N>(s, &options)? else {
        return Err(field("uncertainty", "the study has no [uncertainty] table: there is no sweep to re-run".into()));
    };
    let plant = s.plant::<A>()?;
    let base = s.plant_joints(&plant);
    let draws: Vec<(usize, crate::sweep::Draw<N>)> = match which {
        Rerun::Sample(k) => {
            if k >= plan.samples() {
                return Err(field(
                    "uncertainty.samples",
                    format!(
                        "sample {k} is out of range: the sweep has {} samples, 0 to {}",
                        plan.samples(),
                        plan.samples() - 1
                    ),
                ));
            }
            let count = <A::Params as hinfgen_sim::ParamSet>::NAMES.len();
            (0..plan.run_names().len()).map(|r| (r, plan.draw(k, count))).collect()
        }
        Rerun::Worst => {
            if plan.file().worst_case.is_none() {
                return Err(field(
                    "uncertainty.worst_case",
                    "the table has no worst_case search to re-run (worst_case = { metric = \"max_abs_e\", budget = N })"
                        .into(),
                ));
            }
            let results = run_study::<A, N>(s, &options, progress)?;
            results
                .worst
                .iter()
                .enumerate()
                .map(|(r, w)| (r, plan.draw_at(&w.factors.iter().map(|(_, x)| *x).collect::<Vec<_>>())))
                .collect()
        }
    };
    let pairs: Vec<(&crate::spec::ControllerFile, &crate::spec::CaseFile)> =
        plan.controllers().iter().flat_map(|c| plan.cases().iter().map(move |case| (c, case))).collect();
    let every = (s.file.norm_sampling / s.file.step).round() as usize;
    draws
        .into_iter()
        .map(|(r, d)| {
            let (c, case) = pairs[r];
            let name = format!("{}/{}", c.name, case.name);
            let (params, joints) = plan.realise::<A>(&plant, &base, &d);
            let params = params.map_err(|e| field(&format!("plant.{}", e.field), e.message))?;
            let run = hinfgen_sim::simulate::simulate::<A, N>(&s.scenario::<A>(c, case, params, &joints)?)
                .map_err(|e| StudyError::Run { path: s.path.clone(), run: name, source: Box::new(e) })?;
            let discrete_norm = crate::study::discrete_norm(&run, every);
            Ok((d.factors, RunResult { controller: c.clone(), case: case.clone(), run, discrete_norm }))
        })
        .collect()
}
