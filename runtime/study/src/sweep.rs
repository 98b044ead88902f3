//! Monte Carlo robustness analysis: a study's `[uncertainty]` table.
//!
//! Each sample draws a factor for every uncertain parameter of every link (or joint) it names,
//! applies it to the study's plant (after `[plant]`, see [`crate::plant`]), and runs the chosen
//! controllers on the chosen cases. The certificate γ* covers only the nominal plant; the sweep
//! measures what happens beyond it: the distribution of max |e| and of ‖e‖ L2 per joint, the
//! worst sample, and how often a run diverged or saturated its torque.
//!
//! Samples run in parallel (rayon). Sample k draws from its own ChaCha8 stream (seed, stream k),
//! so the results do not depend on the number of threads or their schedule.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use rayon::prelude::*;

use hinfgen_sim::friction::JointFriction;
use hinfgen_sim::plant::{FRICTION_NAMES, friction_field};
use hinfgen_sim::simulate::{self as sim, Evaluation};
use hinfgen_sim::{Arm, ParamSet};

use crate::error::StudyError;
use crate::plant::{FieldError, Plant};
use crate::spec::{CaseFile, ControllerFile};
pub use crate::spec::{DistributionKind, ParameterFile, UncertaintyFile};
use crate::study::Study;

/// The most samples a sweep may ask for.
pub const MAX_SAMPLES: usize = 1_000_000;

/// The most simulations a search may run per controller and case.
pub const MAX_BUDGET: usize = 100_000;

/// The budget of a `worst_case` table as a count, or what it must be.
pub fn check_budget(budget: f64) -> Result<usize, String> {
    if budget.is_finite() && budget.fract() == 0.0 && (1.0..=MAX_BUDGET as f64).contains(&budget) {
        Ok(budget as usize)
    } else {
        Err(format!("must be a whole number of simulations per controller and case, 1 to {MAX_BUDGET}, got {budget}"))
    }
}

/// What a factor multiplies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Target {
    /// `ParamSet::NAMES[k]` of a link.
    Param(usize),
    /// The payload's mass (0) or offset (1).
    Payload(usize),
    /// Friction parameter `FRICTION_NAMES[k]` of a joint.
    Friction(usize),
}

/// A validated uncertain parameter.
#[derive(Debug, Clone)]
struct Uncertain {
    target: Target,
    name: String,
    /// Links or joints, from 0; `[0]` for the payload.
    links: Vec<usize>,
    distribution: DistributionKind,
    spread: f64,
}

/// The factors of one sample.
#[derive(Debug, Clone, PartialEq)]
pub struct Draw<const N: usize> {
    /// Per plant parameter (`ParamSet::NAMES`), per link.
    pub params: Vec<[f64; N]>,
    /// On the payload's mass and offset.
    pub payload: [f64; 2],
    /// Per friction parameter ([`FRICTION_NAMES`]), per joint.
    pub friction: [[f64; N]; 6],
    /// The drawn factors, as `(name[link], factor)`, in the table's order.
    pub factors: Vec<(String, f64)>,
}

/// How one run of a sample ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome<const N: usize> {
    /// The run reached the horizon.
    Finished {
        /// max |e| per joint [rad].
        max_e: [f64; N],
        /// ‖e‖ L2 per joint [rad √s].
        l2_e: [f64; N],
        /// Whether any joint's torque reached its effort limit.
        saturated: bool,
    },
    /// The run stopped: it diverged, or the plant drawn was not physical.
    Failed(String),
}

/// One controller on one case, over every sample.
#[derive(Debug, Clone)]
pub struct SweepRuns<const N: usize> {
    /// The controller.
    pub controller: ControllerFile,
    /// The case.
    pub case: CaseFile,
    /// One outcome per sample.
    pub outcomes: Vec<Outcome<N>>,
}

/// A finished sweep.
#[derive(Debug, Clone)]
pub struct Sweep<const N: usize> {
    /// The table it ran.
    pub file: UncertaintyFile,
    /// Every sample's factors.
    pub draws: Vec<Draw<N>>,
    /// Per controller and case.
    pub runs: Vec<SweepRuns<N>>,
}

/// A validated `[uncertainty]` table for a study on arm `A`.
pub struct Uncertainty<const N: usize> {
    file: UncertaintyFile,
    /// The plant parameters of the arm (`ParamSet::NAMES.len()`), which a draw covers.
    param_count: usize,
    /// How the runs evaluate the law and the plant.
    evaluation: Evaluation,
    parameters: Vec<Uncertain>,
    controllers: Vec<ControllerFile>,
    cases: Vec<CaseFile>,
}

impl<const N: usize> Uncertainty<N> {
    /// Validate `file` against `study` on arm `A`; errors name `uncertainty.<field>`.
    pub fn new<A: Arm<N>>(study: &Study<N>, file: &UncertaintyFile) -> Result<Self, StudyError> {
        let err = |field: &str, message: String| StudyError::Field {
            path: study.path.clone(),
            field: format!("uncertainty.{field}"),
            message,
        };
        if !(1..=MAX_SAMPLES).contains(&file.samples) {
            let why = if file.worst_case.is_some() {
                "; worst_case starts from the sweep's worst sample, so it needs the sweep"
            } else {
                ""
            };
            return Err(err("samples", format!("must be 1 to {MAX_SAMPLES}, got {}{why}", file.samples)));
        }
        if let Some(w) = &file.worst_case {
            check_budget(w.budget).map_err(|m| err("worst_case.budget", m))?;
        }
        let pick = |field: &str, names: &[String], all: Vec<(String, usize)>| -> Result<Vec<usize>, StudyError> {
            if names.is_empty() {
                return Ok(all.iter().map(|(_, i)| *i).collect());
            }
            names
                .iter()
                .map(|n| {
                    all.iter().find(|(a, _)| a == n).map(|(_, i)| *i).ok_or_else(|| {
                        let known: Vec<&str> = all.iter().map(|(a, _)| a.as_str()).collect();
                        err(field, format!("unknown name {n:?}; the study has {}", known.join(", ")))
                    })
                })
                .collect()
        };
        let f = &study.file;
        let controllers = pick(
            "controllers",
            &file.controllers,
            f.controllers.iter().enumerate().map(|(i, c)| (c.name.clone(), i)).collect(),
        )?
        .into_iter()
        .map(|i| f.controllers[i].clone())
        .collect();
        let cases = pick("cases", &file.cases, f.cases.iter().enumerate().map(|(i, c)| (c.name.clone(), i)).collect())?
            .into_iter()
            .map(|i| f.cases[i].clone())
            .collect();
        if file.parameters.is_empty() {
            return Err(err("parameters", "must list at least one uncertain parameter".to_owned()));
        }
        let names = <A::Params as ParamSet>::NAMES;
        let has_payload = f.plant.as_ref().is_some_and(|p| p.payload.is_some());
        let mut parameters: Vec<Uncertain> = Vec::new();
        for (i, p) in file.parameters.iter().enumerate() {
            let field = |x: &str| format!("parameters[{i}].{x}");
            let target = if let Some(k) = names.iter().position(|n| *n == p.name) {
                Target::Param(k)
            } else if let Some(rest) = p.name.strip_prefix("friction.") {
                let k = FRICTION_NAMES.iter().position(|n| *n == rest).ok_or_else(|| {
                    err(&field("name"), format!("unknown friction parameter; allowed: {}", FRICTION_NAMES.join(", ")))
                })?;
                Target::Friction(k)
            } else if p.name == "payload.mass" || p.name == "payload.com" {
                if !has_payload {
                    return Err(err(&field("name"), format!("{} needs a [plant.payload] table", p.name)));
                }
                Target::Payload(usize::from(p.name == "payload.com"))
            } else {
                let mut allowed: Vec<String> = names.iter().map(|n| (*n).to_owned()).collect();
                allowed.extend(["payload.mass".to_owned(), "payload.com".to_owned()]);
                allowed.extend(FRICTION_NAMES.iter().map(|n| format!("friction.{n}")));
                return Err(err(
                    &field("name"),
                    format!("unknown parameter {:?}; allowed: {}", p.name, allowed.join(", ")),
                ));
            };
            let links: Vec<usize> = match target {
                Target::Payload(_) if !p.links.is_empty() => {
                    return Err(err(&field("links"), "a payload has no links".to_owned()));
                }
                Target::Payload(_) => vec![0],
                _ if p.links.is_empty() => (0..N).collect(),
                _ => {
                    if let Some(l) = p.links.iter().find(|l| !(1..=N).contains(*l)) {
                        return Err(err(&field("links"), format!("link {l} is not in 1..={N}")));
                    }
                    p.links.iter().map(|l| l - 1).collect()
                }
            };
            let limit = match p.distribution {
                DistributionKind::Uniform => 1.0,
                DistributionKind::Normal => 1.0 / 3.0,
            };
            if !(p.spread.is_finite() && p.spread > 0.0 && p.spread < limit) {
                return Err(err(
                    &field("spread"),
                    format!(
                        "must be > 0 and < {} for a {:?} distribution (factors stay > 0), got {}",
                        if limit == 1.0 { "1" } else { "1/3" },
                        p.distribution,
                        p.spread
                    ),
                ));
            }
            for q in &parameters {
                if q.target == target && q.links.iter().any(|l| links.contains(l)) {
                    return Err(err(&field("name"), format!("{} is already uncertain on these links", p.name)));
                }
            }
            parameters.push(Uncertain {
                target,
                name: p.name.clone(),
                links,
                distribution: p.distribution,
                spread: p.spread,
            });
        }
        Ok(Uncertainty {
            file: file.clone(),
            param_count: names.len(),
            evaluation: Evaluation::Fused,
            parameters,
            controllers,
            cases,
        })
    }

    /// The factors of sample `k`.
    pub fn draw(&self, k: usize, param_count: usize) -> Draw<N> {
        let mut rng = ChaCha8Rng::seed_from_u64(self.file.seed);
        rng.set_stream(k as u64);
        let mut d =
            Draw { params: vec![[1.0; N]; param_count], payload: [1.0; 2], friction: [[1.0; N]; 6], factors: vec![] };
        for p in &self.parameters {
            for &l in &p.links {
                let x = match p.distribution {
                    DistributionKind::Uniform => {
                        let u: f64 = rand_distr::Uniform::new_inclusive(-1.0, 1.0).map_or(0.0, |u| u.sample(&mut rng));
                        1.0 + p.spread * u
                    }
                    DistributionKind::Normal => loop {
                        let z: f64 = StandardNormal.sample(&mut rng);
                        if z.abs() <= 3.0 {
                            break 1.0 + p.spread * z;
                        }
                    },
                };
                match p.target {
                    Target::Param(i) => d.params[i][l] = x,
                    Target::Payload(i) => d.payload[i] = x,
                    Target::Friction(i) => d.friction[i][l] = x,
                }
                let label = if matches!(p.target, Target::Payload(_)) {
                    p.name.clone()
                } else {
                    format!("{}[{}]", p.name, l + 1)
                };
                d.factors.push((label, x));
            }
        }
        d
    }

    /// The same sweep with its runs evaluating the law and the plant as `evaluation` says (the
    /// default is [`Evaluation::Fused`]; the benchmarks measure both).
    #[must_use]
    pub fn with_evaluation(mut self, evaluation: Evaluation) -> Self {
        self.evaluation = evaluation;
        self
    }

    /// How many samples the sweep runs.
    #[must_use]
    pub fn samples(&self) -> usize {
        self.file.samples
    }

    /// The controller/case pairs every sample runs, as `(controller, case)` names, in the order of
    /// [`Sweep::runs`].
    #[must_use]
    pub fn run_names(&self) -> Vec<(String, String)> {
        self.controllers
            .iter()
            .flat_map(|c| self.cases.iter().map(|case| (c.name.clone(), case.name.clone())))
            .collect()
    }

    /// Run the sweep on `plant`; `progress` is called after every sample, from any thread.
    pub fn run<A: Arm<N>>(&self, study: &Study<N>, plant: &Plant<A::Params>, progress: &(dyn Fn() + Sync)) -> Sweep<N> {
        self.assemble(self.run_range::<A>(study, plant, 0..self.file.samples, progress))
    }

    /// Run samples `range` of the sweep on `plant` (a shard of it): per sample, one outcome per
    /// controller/case pair of [`Uncertainty::run_names`]. Sample k's plant depends on k alone,
    /// so shards of any size give the outcomes of the whole sweep.
    pub fn run_range<A: Arm<N>>(
        &self,
        study: &Study<N>,
        plant: &Plant<A::Params>,
        range: core::ops::Range<usize>,
        progress: &(dyn Fn() + Sync),
    ) -> Vec<Vec<Outcome<N>>> {
        let count = <A::Params as ParamSet>::NAMES.len();
        let base = study.plant_joints(plant);
        range
            .into_par_iter()
            .map(|k| {
                let d = self.draw(k, count);
                let (params, joints) = self.realise::<A>(plant, &base, &d);
                let mut outcomes = Vec::with_capacity(self.controllers.len() * self.cases.len());
                for c in &self.controllers {
                    for case in &self.cases {
                        outcomes.push(self.outcome::<A>(study, &params, &joints, c, case));
                    }
                }
                progress();
                outcomes
            })
            .collect()
    }

    /// The plant of draw `d`: `plant`'s parameters with its factors (or why they are not
    /// physical), and the joints' friction parameters `base` times its friction factors.
    pub(crate) fn realise<A: Arm<N>>(
        &self,
        plant: &Plant<A::Params>,
        base: &[JointFriction; N],
        d: &Draw<N>,
    ) -> (Result<A::Params, FieldError>, [JointFriction; N]) {
        let params = plant.realise(&mut |i, l| d.params[i][l], d.payload);
        let mut joints = *base;
        for (j, joint) in joints.iter_mut().enumerate() {
            for (i, f) in d.friction.iter().enumerate() {
                *friction_field(joint, i) *= f[j];
            }
        }
        (params, joints)
    }

    /// How controller `c` on `case` ends on a plant of [`Uncertainty::realise`].
    pub(crate) fn outcome<A: Arm<N>>(
        &self,
        study: &Study<N>,
        params: &Result<A::Params, FieldError>,
        joints: &[JointFriction; N],
        c: &ControllerFile,
        case: &CaseFile,
    ) -> Outcome<N> {
        match params {
            Err(FieldError { field, message }) => Outcome::Failed(format!("plant.{field}: {message}")),
            Ok(p) => match study
                .scenario::<A>(c, case, *p, joints)
                .map_err(|e| e.to_string())
                .and_then(|s| sim::simulate_metrics_with::<A, N>(&s, self.evaluation).map_err(|e| e.to_string()))
            {
                Ok((m, _)) => {
                    Outcome::Finished { max_e: m.max_e, l2_e: m.l2_e, saturated: m.saturated.iter().any(|s| *s > 0.0) }
                }
                Err(e) => Outcome::Failed(e),
            },
        }
    }

    /// The box the factors lie in, one coordinate per factor in the order of [`Draw::factors`]:
    /// its label and its bounds, [1 − spread, 1 + spread] for a uniform factor and
    /// [1 − 3 spread, 1 + 3 spread] for a normal one (truncated there).
    #[must_use]
    pub fn bounds(&self) -> Vec<(String, f64, f64)> {
        let mut out = Vec::new();
        for p in &self.parameters {
            let half = match p.distribution {
                DistributionKind::Uniform => p.spread,
                DistributionKind::Normal => 3.0 * p.spread,
            };
            for &l in &p.links {
                let label = if matches!(p.target, Target::Payload(_)) {
                    p.name.clone()
                } else {
                    format!("{}[{}]", p.name, l + 1)
                };
                out.push((label, 1.0 - half, 1.0 + half));
            }
        }
        out
    }

    /// The draw whose factors are `x`, in the order of [`Uncertainty::bounds`].
    ///
    /// # Panics
    /// If `x` has not one value per factor.
    #[must_use]
    pub fn draw_at(&self, x: &[f64]) -> Draw<N> {
        let bounds = self.bounds();
        assert_eq!(x.len(), bounds.len(), "one value per factor");
        let mut d = Draw {
            params: vec![[1.0; N]; self.param_count],
            payload: [1.0; 2],
            friction: [[1.0; N]; 6],
            factors: vec![],
        };
        let mut k = 0;
        for p in &self.parameters {
            for &l in &p.links {
                match p.target {
                    Target::Param(i) => d.params[i][l] = x[k],
                    Target::Payload(i) => d.payload[i] = x[k],
                    Target::Friction(i) => d.friction[i][l] = x[k],
                }
                d.factors.push((bounds[k].0.clone(), x[k]));
                k += 1;
            }
        }
        d
    }

    /// The swept controllers, in the order of [`Uncertainty::run_names`].
    #[must_use]
    pub fn controllers(&self) -> &[ControllerFile] {
        &self.controllers
    }

    /// The swept cases, in the order of [`Uncertainty::run_names`].
    #[must_use]
    pub fn cases(&self) -> &[CaseFile] {
        &self.cases
    }

    /// The table as validated.
    #[must_use]
    pub fn file(&self) -> &UncertaintyFile {
        &self.file
    }

    /// The sweep of every sample's outcomes (sample 0 first, as [`Uncertainty::run_range`] gives
    /// them), with each sample's draw recomputed from its stream.
    ///
    /// # Panics
    /// If there are not as many samples as the sweep has, or a sample has not one outcome per
    /// controller/case pair (the callers build them so).
    #[must_use]
    pub fn assemble(&self, per_sample: Vec<Vec<Outcome<N>>>) -> Sweep<N> {
        assert_eq!(per_sample.len(), self.file.samples, "one outcome list per sample");
        let count = self.param_count;
        let mut runs: Vec<SweepRuns<N>> = Vec::new();
        for c in &self.controllers {
            for case in &self.cases {
                runs.push(SweepRuns {
                    controller: c.clone(),
                    case: case.clone(),
                    outcomes: Vec::with_capacity(per_sample.len()),
                });
            }
        }
        let mut draws = Vec::with_capacity(per_sample.len());
        for (k, outcomes) in per_sample.into_iter().enumerate() {
            assert_eq!(outcomes.len(), runs.len(), "one outcome per controller/case pair");
            for (r, o) in runs.iter_mut().zip(outcomes) {
                r.outcomes.push(o);
            }
            draws.push(self.draw(k, count));
        }
        Sweep { file: self.file.clone(), draws, runs }
    }
}

/// Outcomes of a range of samples as flat arrays, for any arm: what a shard of a sweep returns
/// and a results folder stores. Sample-major: the values of sample `start + k`, run `r` (of
/// [`Uncertainty::run_names`]), joint `j` are at `(k * runs + r) * n + j`.
#[derive(Debug, Clone, PartialEq)]
pub struct FlatOutcomes {
    /// The first sample.
    pub start: usize,
    /// How many samples.
    pub samples: usize,
    /// Controller/case pairs per sample.
    pub runs: usize,
    /// Joints.
    pub n: usize,
    /// max |e| per joint [rad]; NaN where the run failed.
    pub max_e: Vec<f64>,
    /// ‖e‖ L2 per joint [rad √s]; NaN where the run failed.
    pub l2_e: Vec<f64>,
    /// Whether the run saturated a torque, at `k * runs + r`.
    pub saturated: Vec<bool>,
    /// The runs that failed: `(sample, run, why)`, the sample counted from 0 in the sweep.
    pub failures: Vec<(usize, usize, String)>,
}

impl FlatOutcomes {
    /// The outcomes of samples `start..` as flat arrays.
    #[must_use]
    pub fn of<const N: usize>(start: usize, per_sample: &[Vec<Outcome<N>>], runs: usize) -> Self {
        let samples = per_sample.len();
        let mut f = FlatOutcomes {
            start,
            samples,
            runs,
            n: N,
            max_e: Vec::with_capacity(samples * runs * N),
            l2_e: Vec::with_capacity(samples * runs * N),
            saturated: Vec::with_capacity(samples * runs),
            failures: Vec::new(),
        };
        for (k, outcomes) in per_sample.iter().enumerate() {
            for (r, o) in outcomes.iter().enumerate() {
                match o {
                    Outcome::Finished { max_e, l2_e, saturated } => {
                        f.max_e.extend_from_slice(max_e);
                        f.l2_e.extend_from_slice(l2_e);
                        f.saturated.push(*saturated);
                    }
                    Outcome::Failed(why) => {
                        f.max_e.extend([f64::NAN; N]);
                        f.l2_e.extend([f64::NAN; N]);
                        f.saturated.push(false);
                        f.failures.push((start + k, r, why.clone()));
                    }
                }
            }
        }
        f
    }

    /// Back to outcomes per sample, or why the arrays do not fit `n` joints and their counts.
    pub fn outcomes<const N: usize>(&self) -> Result<Vec<Vec<Outcome<N>>>, String> {
        let cells = self.samples * self.runs;
        if self.n != N || self.max_e.len() != cells * N || self.l2_e.len() != cells * N || self.saturated.len() != cells
        {
            return Err(format!(
                "sweep outcomes: expected {} samples x {} runs x {N} joints, got n = {} and arrays of {}, {} and {} values",
                self.samples,
                self.runs,
                self.n,
                self.max_e.len(),
                self.l2_e.len(),
                self.saturated.len()
            ));
        }
        let mut out: Vec<Vec<Outcome<N>>> = (0..self.samples)
            .map(|k| {
                (0..self.runs)
                    .map(|r| {
                        let at = (k * self.runs + r) * N;
                        Outcome::Finished {
                            max_e: core::array::from_fn(|j| self.max_e[at + j]),
                            l2_e: core::array::from_fn(|j| self.l2_e[at + j]),
                            saturated: self.saturated[k * self.runs + r],
                        }
                    })
                    .collect()
            })
            .collect();
        for (sample, run, why) in &self.failures {
            let k =
                sample.checked_sub(self.start).filter(|k| *k < self.samples && *run < self.runs).ok_or_else(|| {
                    format!("sweep outcomes: a failure of sample {sample}, run {run} lies outside the outcomes")
                })?;
            out[k][*run] = Outcome::Failed(why.clone());
        }
        Ok(out)
    }
}

/// The percentiles the report gives.
pub const PERCENTILES: [f64; 5] = [50.0, 90.0, 95.0, 99.0, 100.0];

/// Nearest-rank percentiles of `values` (sorted in place); empty: NaN.
pub fn percentiles(values: &mut [f64], ps: &[f64]) -> Vec<f64> {
    values.sort_by(f64::total_cmp);
    ps.iter()
        .map(|p| {
            if values.is_empty() {
                return f64::NAN;
            }
            let rank = ((p / 100.0) * values.len() as f64).ceil() as usize;
            values[rank.clamp(1, values.len()) - 1]
        })
        .collect()
}

/// The statistics of one controller on one case.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary<const N: usize> {
    /// [`PERCENTILES`] of max |e|, per joint.
    pub max_e: [Vec<f64>; N],
    /// [`PERCENTILES`] of ‖e‖ L2, per joint.
    pub l2_e: [Vec<f64>; N],
    /// Share of the samples whose run failed (diverged, or an unphysical plant).
    pub failed: f64,
    /// Share of the samples whose run saturated a torque.
    pub saturated: f64,
    /// The worst sample: the first failed one, else the largest max |e| over the joints.
    pub worst: usize,
    /// Why the worst sample failed, if it did.
    pub worst_failure: Option<String>,
}

/// A run that reached the horizon: (sample, max |e|, ‖e‖ L2, saturated).
type Finished<'a, const N: usize> = (usize, &'a [f64; N], &'a [f64; N], bool);

impl<const N: usize> SweepRuns<N> {
    /// Percentiles, shares and the worst sample.
    pub fn summary(&self) -> Summary<N> {
        let finished: Vec<Finished<'_, N>> = self
            .outcomes
            .iter()
            .enumerate()
            .filter_map(|(k, o)| match o {
                Outcome::Finished { max_e, l2_e, saturated } => Some((k, max_e, l2_e, *saturated)),
                Outcome::Failed(_) => None,
            })
            .collect();
        let total = self.outcomes.len().max(1) as f64;
        let column = |pick: &dyn Fn(&Finished<'_, N>) -> f64| {
            let mut v: Vec<f64> = finished.iter().map(pick).collect();
            percentiles(&mut v, &PERCENTILES)
        };
        let first_failure = self.outcomes.iter().enumerate().find_map(|(k, o)| match o {
            Outcome::Failed(m) => Some((k, m.clone())),
            Outcome::Finished { .. } => None,
        });
        let (worst, worst_failure) = match first_failure {
            Some((k, m)) => (k, Some(m)),
            None => {
                let peak = |x: &[f64; N]| x.iter().fold(0.0_f64, |a, b| a.max(*b));
                let k = finished.iter().max_by(|a, b| peak(a.1).total_cmp(&peak(b.1))).map_or(0, |f| f.0);
                (k, None)
            }
        };
        Summary {
            max_e: core::array::from_fn(|j| column(&|f| f.1[j])),
            l2_e: core::array::from_fn(|j| column(&|f| f.2[j])),
            failed: (self.outcomes.len() - finished.len()) as f64 / total,
            saturated: finished.iter().filter(|f| f.3).count() as f64 / total,
            worst,
            worst_failure,
        }
    }
}
