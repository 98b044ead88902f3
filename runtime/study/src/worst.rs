//! The worst plant in the uncertainty box: a study's `[uncertainty] worst_case`.
//!
//! The Monte Carlo sweep samples the box of the uncertain factors, and its worst sample bounds
//! the worst plant from below. This search looks for a worse one, per swept controller and case:
//! a particle swarm (argmin's `ParticleSwarm`) over the factor coordinates the sweep draws
//! ([`Uncertainty::bounds`]). The box is kept exactly: the swarm clamps every position onto it.
//! Its first swarm is the sweep's worst samples, whose outcomes are known, so its best starts at
//! the sweep's maximum without a simulation; each generation's particles then run in parallel
//! (rayon), and the swarm draws from a xoshiro stream seeded by the table's seed and the pair's
//! place in [`Uncertainty::run_names`], so that a search finds the same plant on every run and
//! at every thread count.
//!
//! The maxima of a tracking error over a box of masses usually lie on its faces and corners (the
//! error grows with the mismatch); a particle that flies out of the box is put back on its
//! surface, so the swarm searches there as well as inside.

use std::sync::Mutex;

use argmin::core::{CostFunction, Error, PopulationState, Problem, Solver, State};
use argmin::solver::particleswarm::{Particle, ParticleSwarm};
use rand_xoshiro::Xoshiro256PlusPlus;
use rand_xoshiro::rand_core::{RngCore, SeedableRng};

use hinfgen_sim::Arm;
use hinfgen_sim::friction::JointFriction;

use crate::plant::Plant;
use crate::spec::{CaseFile, ControllerFile};
pub use crate::spec::{WorstCaseFile, WorstMetric};
use crate::study::{RunResult, Study};
pub use crate::sweep::{MAX_BUDGET, check_budget};
use crate::sweep::{Outcome, Sweep, Uncertainty};

/// Below this max |e| [rad] the study's own run tracks to round-off, and a ratio to it means
/// nothing.
pub const RATIO_FLOOR: f64 = 1e-9;

impl WorstMetric {
    /// The name as study files spell it.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            WorstMetric::MaxAbsE => "max_abs_e",
            WorstMetric::L2E => "l2_e",
            WorstMetric::Ratio => "ratio",
        }
    }

    /// What it measures, for reports.
    #[must_use]
    pub fn describe(self) -> &'static str {
        match self {
            WorstMetric::MaxAbsE => "max |e| over the joints [rad]",
            WorstMetric::L2E => "‖e‖ L2 of the error vector, √(Σ_j ‖e_j‖²) [rad·√s]",
            WorstMetric::Ratio => {
                "max |e| over the joints relative to the same run's on the study's own plant (every factor 1)"
            }
        }
    }

    /// The metric and its unit, for a figure's axis.
    #[must_use]
    pub fn axis(self) -> &'static str {
        match self {
            WorstMetric::MaxAbsE => "max |e| [rad]",
            WorstMetric::L2E => "‖e‖ L2 [rad·√s]",
            WorstMetric::Ratio => "max |e| / the study plant's",
        }
    }

    /// The metric of an outcome; `nominal` is the study's own run's max |e| over the joints
    /// (read by `ratio` only). A failed run is the worst there is: +∞.
    #[must_use]
    pub fn of<const N: usize>(self, o: &Outcome<N>, nominal: f64) -> f64 {
        let Outcome::Finished { max_e, l2_e, .. } = o else { return f64::INFINITY };
        let peak = max_e.iter().fold(0.0_f64, |a, b| a.max(*b));
        let v = match self {
            WorstMetric::MaxAbsE => peak,
            WorstMetric::L2E => l2_e.iter().map(|x| x * x).sum::<f64>().sqrt(),
            WorstMetric::Ratio => peak / nominal,
        };
        if v.is_nan() { f64::INFINITY } else { v }
    }
}

/// The search's result for one controller on one case.
#[derive(Debug, Clone)]
pub struct WorstCase<const N: usize> {
    /// The controller.
    pub controller: ControllerFile,
    /// The case.
    pub case: CaseFile,
    /// What was maximised.
    pub metric: WorstMetric,
    /// The sweep's maximum of the metric.
    pub monte_carlo: f64,
    /// The sweep's sample that gives it.
    pub monte_carlo_sample: usize,
    /// The metric of the worst plant found (at least `monte_carlo`).
    pub found: f64,
    /// Its factors, as `(name[link], factor)` in the order of [`crate::sweep::Draw::factors`].
    pub factors: Vec<(String, f64)>,
    /// How its run ended.
    pub outcome: Outcome<N>,
    /// The simulations the search ran (at most the budget).
    pub simulations: usize,
    /// The simulations run when the search first reached `found` (0: the sweep's sample).
    pub found_at: usize,
    /// The best metric against the simulations run, from (0, `monte_carlo`), one point per
    /// generation of the swarm.
    pub convergence: Vec<(usize, f64)>,
    /// Why no search ran (the sweep's worst run failed, or the ratio has no nominal to divide
    /// by); `None` when it ran.
    pub skipped: Option<String>,
}

/// Particles of the swarm for `d` factors: enough to span the box, few enough for generations.
fn swarm_size(d: usize, budget: usize) -> usize {
    (4 * d).clamp(8, 32).min(budget)
}

/// A uniform draw in [lo, hi] from the stream.
fn uniform(rng: &mut Xoshiro256PlusPlus, lo: f64, hi: f64) -> f64 {
    let u = (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
    lo + (hi - lo) * u
}

/// One controller on one case as the swarm's cost: the negated metric of the plant at the
/// factors, every outcome kept to report the best one's.
struct Objective<'a, A: Arm<N>, const N: usize> {
    plan: &'a Uncertainty<N>,
    study: &'a Study<N>,
    plant: &'a Plant<A::Params>,
    base: [JointFriction; N],
    controller: &'a ControllerFile,
    case: &'a CaseFile,
    metric: WorstMetric,
    nominal: f64,
    seen: Mutex<Vec<(Vec<f64>, Outcome<N>)>>,
    progress: &'a (dyn Fn() + Sync),
}

impl<A: Arm<N>, const N: usize> CostFunction for Objective<'_, A, N> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, x: &Vec<f64>) -> Result<f64, Error> {
        let d = self.plan.draw_at(x);
        let (params, joints) = self.plan.realise::<A>(self.plant, &self.base, &d);
        let o = self.plan.outcome::<A>(self.study, &params, &joints, self.controller, self.case);
        let v = self.metric.of(&o, self.nominal);
        self.seen.lock().unwrap_or_else(std::sync::PoisonError::into_inner).push((x.clone(), o));
        (self.progress)();
        Ok(-v)
    }
}

/// The simulations the searches of `plan` may run in all: the budget for every swept pair.
#[must_use]
pub fn total_budget<const N: usize>(plan: &Uncertainty<N>) -> usize {
    plan.file().worst_case.as_ref().and_then(|w| check_budget(w.budget).ok()).unwrap_or(0) * plan.run_names().len()
}

/// Search the worst plant for every swept controller and case of `plan`, from `sweep` (its
/// outcomes) on `plant`; `runs` are the study's own runs (the ratio's nominal). `progress` is
/// called after every simulation, from any thread. Empty when the table has no `worst_case`.
pub fn search<A: Arm<N>, const N: usize>(
    plan: &Uncertainty<N>,
    study: &Study<N>,
    plant: &Plant<A::Params>,
    sweep: &Sweep<N>,
    runs: &[RunResult<N>],
    progress: &(dyn Fn() + Sync),
) -> Vec<WorstCase<N>> {
    let Some(w) = plan.file().worst_case.clone() else { return Vec::new() };
    let budget = check_budget(w.budget).unwrap_or(1);
    let bounds = plan.bounds();
    let (lo, hi): (Vec<f64>, Vec<f64>) = bounds.iter().map(|(_, a, b)| (*a, *b)).unzip();
    let base = study.plant_joints(plant);
    sweep
        .runs
        .iter()
        .enumerate()
        .map(|(pair, r)| {
            let nominal = runs
                .iter()
                .find(|x| x.controller.name == r.controller.name && x.case.name == r.case.name)
                .map_or(f64::NAN, |x| x.run.metrics.max_e.iter().fold(0.0_f64, |a, b| a.max(*b)));
            let values: Vec<f64> = r.outcomes.iter().map(|o| w.metric.of(o, nominal)).collect();
            // The sweep's samples, worst first (the earlier of equals first).
            let mut order: Vec<usize> = (0..values.len()).collect();
            order.sort_by(|a, b| values[*b].total_cmp(&values[*a]).then(a.cmp(b)));
            let k = order[0];
            let mut result = WorstCase {
                controller: r.controller.clone(),
                case: r.case.clone(),
                metric: w.metric,
                monte_carlo: values[k],
                monte_carlo_sample: k,
                found: values[k],
                factors: sweep.draws[k].factors.clone(),
                outcome: r.outcomes[k].clone(),
                simulations: 0,
                found_at: 0,
                convergence: vec![(0, values[k])],
                skipped: None,
            };
            if w.metric == WorstMetric::Ratio && (nominal.is_nan() || nominal < RATIO_FLOOR) {
                result.skipped = Some(format!(
                    "the study's own plant tracks to round-off (max |e| = {nominal:.3e} rad): a ratio to it is undefined"
                ));
                return result;
            }
            if let Outcome::Failed(why) = &r.outcomes[k] {
                result.skipped = Some(format!("the sweep's sample #{k} failed already ({why}): no plant is worse"));
                return result;
            }
            let objective = Objective::<A, N> {
                plan,
                study,
                plant,
                base,
                controller: &r.controller,
                case: &r.case,
                metric: w.metric,
                nominal,
                seen: Mutex::new(Vec::new()),
                progress,
            };
            match swarm(&objective, &lo, &hi, budget, plan.file().seed, pair, &order, sweep, &values, &r.outcomes) {
                Ok((found, x, simulations, convergence)) => {
                    let seen = objective.seen.into_inner().unwrap_or_else(std::sync::PoisonError::into_inner);
                    if let Some((_, o)) = seen.iter().find(|(y, _)| *y == x) {
                        result.outcome = o.clone();
                        result.factors = plan.draw_at(&x).factors;
                        result.found = found;
                    }
                    result.found_at = convergence.iter().find(|(_, v)| *v >= result.found).map_or(0, |(n, _)| *n);
                    result.simulations = simulations;
                    result.convergence = convergence;
                }
                Err(e) => result.skipped = Some(format!("the particle swarm stopped: {e}")),
            }
            result
        })
        .collect()
}

/// What a swarm gives: the best metric, its factors, the simulations run and the convergence.
type Swarmed = (f64, Vec<f64>, usize, Vec<(usize, f64)>);

/// The particle swarm of one pair: its first swarm the sweep's samples in `order` (worst first)
/// with their `values`, filled with seeded draws in the box when the sweep has fewer, then as
/// many generations as the budget allows. Gives the best metric, its factors, the simulations
/// run and the convergence curve.
#[allow(clippy::too_many_arguments)]
fn swarm<A: Arm<N>, const N: usize>(
    objective: &Objective<'_, A, N>,
    lo: &[f64],
    hi: &[f64],
    budget: usize,
    seed: u64,
    pair: usize,
    order: &[usize],
    sweep: &Sweep<N>,
    values: &[f64],
    outcomes: &[Outcome<N>],
) -> Result<Swarmed, Error> {
    let size = swarm_size(lo.len(), budget);
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed ^ (pair as u64 + 1).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    let velocity = |rng: &mut Xoshiro256PlusPlus| -> Vec<f64> {
        lo.iter().zip(hi).map(|(a, b)| uniform(rng, -(b - a), b - a)).collect()
    };
    let mut particles = Vec::with_capacity(size);
    {
        let mut seen = objective.seen.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        for &k in order.iter().filter(|k| values[**k].is_finite()).take(size) {
            let x: Vec<f64> = sweep.draws[k].factors.iter().map(|(_, f)| *f).collect();
            seen.push((x.clone(), outcomes[k].clone()));
            particles.push(Particle::new(x, -values[k], velocity(&mut rng)));
        }
    }
    let fill: Vec<Vec<f64>> =
        (particles.len()..size).map(|_| lo.iter().zip(hi).map(|(a, b)| uniform(&mut rng, *a, *b)).collect()).collect();
    let mut problem = Problem::new(objective);
    let costs = problem.bulk_cost(&fill)?;
    for (x, c) in fill.iter().zip(costs) {
        particles.push(Particle::new(x.clone(), c, velocity(&mut rng)));
    }
    let mut simulations = fill.len();
    let mut convergence = vec![(0, values[order[0]])];
    let mut solver = ParticleSwarm::new((lo.to_vec(), hi.to_vec()), size).with_rng_generator(rng);
    let (mut state, _) = solver.init(&mut problem, PopulationState::new().population(particles))?;
    if simulations > 0 {
        convergence.push((simulations, -state.cost));
    }
    while simulations + size <= budget {
        let (next, _) = solver.next_iter(&mut problem, state)?;
        state = next;
        simulations += size;
        convergence.push((simulations, -state.cost));
    }
    let best = state.individual.map(|p| p.position).unwrap_or_default();
    Ok((-state.cost, best, simulations, convergence))
}

impl<A: Arm<N>, const N: usize> CostFunction for &Objective<'_, A, N> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, x: &Vec<f64>) -> Result<f64, Error> {
        (**self).cost(x)
    }
}
