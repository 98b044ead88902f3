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
use serde::Deserialize;

use crate::arm::{Arm, ParamSet};
use crate::plant::{FRICTION_NAMES, FieldError, Plant, friction_field};
use crate::report::{Figure, Panel, Section, Series, Table};
use crate::sim;
use crate::study::{CaseFile, ControllerFile, Study, StudyError};

/// The most samples a sweep may ask for.
pub const MAX_SAMPLES: usize = 1_000_000;

/// A study file's `[uncertainty]` table.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UncertaintyFile {
    /// Number of samples, 1 to [`MAX_SAMPLES`].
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
            return Err(err("samples", format!("must be 1 to {MAX_SAMPLES}, got {}", file.samples)));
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
        Ok(Uncertainty { file: file.clone(), parameters, controllers, cases })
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

    /// Run the sweep on `plant`; `progress` is called after every sample, from any thread.
    pub fn run<A: Arm<N>>(&self, study: &Study<N>, plant: &Plant<A::Params>, progress: &(dyn Fn() + Sync)) -> Sweep<N> {
        let count = <A::Params as ParamSet>::NAMES.len();
        let base = study.plant_joints(plant);
        let per_sample: Vec<(Draw<N>, Vec<Outcome<N>>)> = (0..self.file.samples)
            .into_par_iter()
            .map(|k| {
                let d = self.draw(k, count);
                let params = plant.realise(&mut |i, l| d.params[i][l], d.payload);
                let mut joints = base;
                for (j, joint) in joints.iter_mut().enumerate() {
                    for (i, f) in d.friction.iter().enumerate() {
                        *friction_field(joint, i) *= f[j];
                    }
                }
                let mut outcomes = Vec::with_capacity(self.controllers.len() * self.cases.len());
                for c in &self.controllers {
                    for case in &self.cases {
                        outcomes.push(match &params {
                            Err(FieldError { field, message }) => Outcome::Failed(format!("plant.{field}: {message}")),
                            Ok(p) => match sim::simulate_metrics::<A, N>(&study.scenario::<A>(c, case, *p, &joints)) {
                                Ok((m, _)) => Outcome::Finished {
                                    max_e: m.max_e,
                                    l2_e: m.l2_e,
                                    saturated: m.saturated.iter().any(|s| *s > 0.0),
                                },
                                Err(e) => Outcome::Failed(e.to_string()),
                            },
                        });
                    }
                }
                progress();
                (d, outcomes)
            })
            .collect();
        let mut runs: Vec<SweepRuns<N>> = Vec::new();
        for c in &self.controllers {
            for case in &self.cases {
                runs.push(SweepRuns { controller: c.clone(), case: case.clone(), outcomes: Vec::new() });
            }
        }
        let mut draws = Vec::with_capacity(per_sample.len());
        for (d, outcomes) in per_sample {
            for (r, o) in runs.iter_mut().zip(outcomes) {
                r.outcomes.push(o);
            }
            draws.push(d);
        }
        Sweep { file: self.file.clone(), draws, runs }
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

/// A percentile in the report's number format; "–" where no run finished.
fn sci(x: f64) -> String {
    if x.is_nan() { "–".to_owned() } else { crate::report::num(x) }
}

fn percent(x: f64) -> String {
    format!("{:.1} %", 100.0 * x)
}

/// The report's robustness section: the sweep's setup, per controller and case the shares of
/// failed and saturated runs and the worst sample, percentile tables of max |e| and ‖e‖ L2 per
/// joint, and a figure of the empirical distribution of max |e|, one panel per joint.
pub fn report_section<const N: usize>(sweep: &Sweep<N>, study: &Study<N>) -> Section {
    use std::fmt::Write as _;
    let f = &sweep.file;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "The certificate γ* holds for the controller's own model, without torque saturation. This sweep measures \
        beyond it: {} samples (seed {}) of a plant around the study's ({}), each factor drawn independently per link \
        or joint:\n",
        f.samples,
        f.seed,
        study.plant_text()
    );
    let _ = writeln!(s, "| parameter | links / joints | factor |");
    let _ = writeln!(s, "|---|---|---|");
    for p in &f.parameters {
        let links = if p.name.starts_with("payload.") {
            "–".to_owned()
        } else if p.links.is_empty() {
            "all".to_owned()
        } else {
            p.links.iter().map(ToString::to_string).collect::<Vec<_>>().join(", ")
        };
        let range = match p.distribution {
            DistributionKind::Uniform => format!("uniform in [{}, {}]", 1.0 - p.spread, 1.0 + p.spread),
            DistributionKind::Normal => format!(
                "normal, mean 1, σ = {}, truncated to [{}, {}]",
                p.spread,
                1.0 - 3.0 * p.spread,
                1.0 + 3.0 * p.spread
            ),
        };
        let _ = writeln!(s, "| {} | {links} | {range} |", p.name);
    }
    let _ = writeln!(
        s,
        "\nPercentiles are nearest-rank over the runs that reached the horizon. A failed run diverged (or drew an \
        unphysical plant); a saturated run hit an effort limit at least once. The worst sample is the first failed \
        one, else the one with the largest max |e| over the joints.\n"
    );
    let heads: Vec<String> =
        PERCENTILES.iter().map(|p| if *p == 100.0 { "max".to_owned() } else { format!("p{p}") }).collect();
    let head = |what: &str| {
        let mut h = vec!["controller".to_owned(), "case".to_owned(), "joint".to_owned()];
        h.extend(heads.iter().map(|p| format!("{what} {p}")));
        h
    };
    let mut max_table = Table { head: head("max\\|e\\| [rad]"), rows: vec![] };
    let mut l2_table = Table { head: head("‖e‖ L2 [rad·√s]"), rows: vec![] };
    let mut values = Vec::new();
    for r in &sweep.runs {
        let sum = r.summary();
        let key = format!("sweep.{}.{}", r.controller.name, r.case.name);
        let worst = &sweep.draws[sum.worst];
        let factors: Vec<String> = worst.factors.iter().map(|(n, x)| format!("{n} × {x:.4}")).collect();
        let how = match (&sum.worst_failure, &r.outcomes[sum.worst]) {
            (None, Outcome::Finished { max_e, .. }) => {
                format!("max |e| = [{}] rad", max_e.iter().map(|x| sci(*x)).collect::<Vec<_>>().join(", "))
            }
            (Some(m), _) | (None, Outcome::Failed(m)) => format!("failed: {m}"),
        };
        let _ = writeln!(
            s,
            "- **{}, {}**: failed {}, saturated {}; worst sample #{} ({how}): {}.",
            r.controller.label,
            r.case.label,
            percent(sum.failed),
            percent(sum.saturated),
            sum.worst,
            factors.join(", ")
        );
        for j in 0..N {
            let row = |v: &[f64]| {
                let mut cells = vec![r.controller.label.clone(), r.case.label.clone(), (j + 1).to_string()];
                cells.extend(v.iter().map(|x| sci(*x)));
                cells
            };
            max_table.rows.push(row(&sum.max_e[j]));
            l2_table.rows.push(row(&sum.l2_e[j]));
            for (k, p) in heads.iter().enumerate() {
                values.push((format!("{key}.max_e{}.{p}", j + 1), sum.max_e[j][k]));
                values.push((format!("{key}.l2_e{}.{p}", j + 1), sum.l2_e[j][k]));
            }
        }
        values.push((format!("{key}.failed_pct"), 100.0 * sum.failed));
        values.push((format!("{key}.saturated_pct"), 100.0 * sum.saturated));
    }
    let panels_of = |what: &str, unit: &str, l2: bool| -> Vec<Panel> {
        (0..N)
            .map(|j| Panel {
                title: format!("joint {}", j + 1),
                x: format!("{what} [{unit}]"),
                y: "share of samples ≤ x".to_owned(),
                series: sweep
                    .runs
                    .iter()
                    .map(|r| Series::line(format!("{}, {}", r.controller.label, r.case.label), cdf(r, j, l2)))
                    .collect(),
                references: vec![],
            })
            .collect()
    };
    let panels = panels_of("max |e|", "rad", false);
    let l2_panels = panels_of("‖e‖ L2", "rad·√s", true);
    Section {
        values,
        title: "Robustness: Monte Carlo over an uncertain plant".to_owned(),
        markdown: s,
        tables: vec![max_table, l2_table],
        figures: vec![
            Figure {
                stem: "robustness_max_e".to_owned(),
                title: format!("Empirical distribution of max |e| per joint over {} plants", f.samples),
                columns: N.min(2),
                panels,
            },
            Figure {
                stem: "robustness_l2_e".to_owned(),
                title: format!("Empirical distribution of ‖e‖ L2 per joint over {} plants", f.samples),
                columns: N.min(2),
                panels: l2_panels,
            },
        ],
    }
}

/// The empirical distribution of joint `j`'s max |e| (or, with `l2`, its ‖e‖ L2) over the runs
/// that finished, as a share of all samples (a curve that ends below 1 leaves out the failed
/// runs); at most ~500 points.
fn cdf<const N: usize>(r: &SweepRuns<N>, j: usize, l2: bool) -> Vec<(f64, f64)> {
    let mut v: Vec<f64> = r
        .outcomes
        .iter()
        .filter_map(|o| match o {
            Outcome::Finished { max_e, l2_e, .. } => Some(if l2 { l2_e[j] } else { max_e[j] }),
            Outcome::Failed(_) => None,
        })
        .collect();
    v.sort_by(f64::total_cmp);
    let n = r.outcomes.len().max(1) as f64;
    let every = (v.len() / 500).max(1);
    let mut points: Vec<(f64, f64)> =
        v.iter().enumerate().step_by(every).map(|(i, x)| (*x, (i + 1) as f64 / n)).collect();
    if let Some(last) = v.last() {
        points.push((*last, v.len() as f64 / n));
    }
    points
}
