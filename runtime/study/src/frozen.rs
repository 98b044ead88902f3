//! The frozen-configuration linear analysis of a study: every controller's closed loop
//! linearised about its reference at instants along the trajectory, for the controller's model
//! and for the study's simulated plant when it differs, and its frequency response, H∞ norm,
//! poles and loop-at-a-time disk margins, continuous and, under `control_period`, sampled
//! through a zero-order hold.

use hinfgen_sim::DMatrix;
use hinfgen_sim::analysis::{self, Linearised};
use hinfgen_sim::linear::{C64, Margins, Spectrum, log_grid};
use hinfgen_sim::{Arm, Law};

use crate::error::StudyError;
use crate::study::Study;

/// Instants of the reference the loop is frozen at: evenly spaced over the motion, both ends.
pub const CONFIGURATIONS: usize = 9;

/// The sampled loop at one configuration.
#[derive(Debug, Clone, PartialEq)]
pub struct Sampled {
    /// Φ = e^(A T) of the plant held between samples.
    pub phi: DMatrix<f64>,
    /// Γ = ∫₀ᵀ e^(A s) ds B.
    pub gamma: DMatrix<f64>,
    /// Eigenvalues of Φ + Γ K, sorted by real part, largest first.
    pub poles: Vec<C64>,
    /// The disk margins of each joint's loop on the unit circle, up to the Nyquist frequency.
    pub margins: Vec<Margins>,
}

/// One configuration of the reference and the loop frozen there.
#[derive(Debug, Clone, PartialEq)]
pub struct Point<const N: usize> {
    /// The instant of the reference [s].
    pub t: f64,
    /// The reference configuration there [rad or m].
    pub q: [f64; N],
    /// The loop linearised there.
    pub linear: Linearised,
    /// The closed loop's poles [1/s], sorted by real part, largest first.
    pub poles: Vec<C64>,
    /// ‖w → W x‖∞ and its frequency [rad/s]; `None` if the frozen loop is unstable.
    pub weighted_error: Option<(f64, f64)>,
    /// ‖w → [W x; √r u]‖∞ and its frequency [rad/s]: what γ* bounds; `None` if unstable.
    pub performance: Option<(f64, f64)>,
    /// σ_max of w → W x at each frequency of [`Frozen::omega`].
    pub sigma: Vec<f64>,
    /// σ_max of w → [W x; √r u] at each frequency of [`Frozen::omega`].
    pub sigma_performance: Vec<f64>,
    /// Each joint's loop margins, the other loops closed.
    pub margins: Vec<Margins>,
    /// The sampled loop, under the study's `control_period`.
    pub sampled: Option<Sampled>,
}

/// Which plant a loop is linearised on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlantKind {
    /// The controller's model (the arm's nominal parameters, or its known payload).
    Nominal,
    /// The study's simulated plant (`[plant]`).
    Study,
}

impl PlantKind {
    /// Its key in report values and in the Python binding's records: "nominal" or "plant".
    #[must_use]
    pub fn key(self) -> &'static str {
        match self {
            PlantKind::Nominal => "nominal",
            PlantKind::Study => "plant",
        }
    }

    /// Its name in reports.
    #[must_use]
    pub fn label(self) -> &'static str {
        match self {
            PlantKind::Nominal => "nominal plant",
            PlantKind::Study => "the study's plant",
        }
    }
}

/// One controller's frozen-configuration analysis on one plant.
#[derive(Debug, Clone, PartialEq)]
pub struct Frozen<const N: usize> {
    /// The controller's name in the study.
    pub controller: String,
    /// The plant.
    pub plant: PlantKind,
    /// The law's certified γ*.
    pub gamma: f64,
    /// Whether the Jacobians are the generated ones (else central differences of the law and the plant).
    pub generated: bool,
    /// The controller's sampling period [s] of the sampled loops (the study's `control_period`).
    pub dt: Option<f64>,
    /// The frequencies of every point's σ curve [rad/s].
    pub omega: Vec<f64>,
    /// The configurations, in time order.
    pub points: Vec<Point<N>>,
}

impl<const N: usize> Frozen<N> {
    /// The point with the largest ‖w → [W x; √r u]‖∞ (an unstable point counts as infinite).
    #[must_use]
    pub fn worst_performance(&self) -> Option<&Point<N>> {
        self.points.iter().max_by(|a, b| {
            let v = |p: &Point<N>| p.performance.map_or(f64::INFINITY, |x| x.0);
            v(a).total_cmp(&v(b))
        })
    }

    /// Per joint, the point where its loop's disk margin is smallest.
    #[must_use]
    pub fn smallest_margins(&self) -> Vec<(&Point<N>, Margins)> {
        (0..N)
            .filter_map(|j| {
                self.points.iter().map(|p| (p, p.margins[j])).min_by(|a, b| a.1.alpha.total_cmp(&b.1.alpha))
            })
            .collect()
    }

    /// Per joint, the sampled loop's smallest disk margin and where; empty without `control_period`.
    #[must_use]
    pub fn smallest_sampled_margins(&self) -> Vec<(&Point<N>, Margins)> {
        (0..N)
            .filter_map(|j| {
                self.points
                    .iter()
                    .filter_map(|p| p.sampled.as_ref().map(|s| (p, s.margins[j])))
                    .min_by(|a, b| a.1.alpha.total_cmp(&b.1.alpha))
            })
            .collect()
    }
}

/// The frozen-configuration analysis of every controller of `study`, on the controller's model
/// and, when the study simulates another plant, on that plant.
pub fn frozen_analysis<A: Arm<N>, const N: usize>(study: &Study<N>) -> Result<Vec<Frozen<N>>, StudyError> {
    let (simulated, _) = study.simulated::<A>()?;
    let end = study.trajectory.end_time();
    let times: Vec<f64> = (0..CONFIGURATIONS).map(|k| end * k as f64 / (CONFIGURATIONS - 1) as f64).collect();
    let effort = study.effort::<A>();
    let period = study.file.control_period;
    let mut out = Vec::new();
    for c in &study.file.controllers {
        let law: Law = study.law::<A>(c);
        let d = study.controller_design::<A>(c)?;
        let nominal = d.model::<A>().unwrap_or(A::NOMINAL);
        let mut plants = vec![(PlantKind::Nominal, nominal)];
        if study.file.plant.is_some() {
            plants.push((PlantKind::Study, simulated));
        }
        for (kind, params) in plants {
            let mut generated = true;
            let linear: Vec<(f64, [f64; N], Linearised, Spectrum)> = times
                .iter()
                .map(|&t| {
                    let r = study.trajectory.at(t);
                    let blocks =
                        analysis::blocks_generated::<A, N>(law, d, &params, &r, &effort).unwrap_or_else(|| {
                            generated = false;
                            analysis::blocks_by_differences::<A, N>(law, d, &params, &r, &effort)
                        });
                    let l = analysis::linearise::<A, N>(law, d, &r.q, &blocks);
                    // The σ systems and the margins all share the closed loop's state matrix.
                    let spectrum = l.plant.spectrum();
                    (t, r.q, l, spectrum)
                })
                .collect();
            // One frequency grid for all the configurations' σ curves.
            let (lo, hi) = linear
                .iter()
                .fold((f64::INFINITY, 0.0_f64), |(lo, hi), (_, _, _, sp)| (lo.min(sp.band.0), hi.max(sp.band.1)));
            let omega = log_grid(lo, hi);
            let points = linear
                .into_iter()
                .map(|(t, q, l, spectrum)| {
                    let to_error = l.to_weighted_error();
                    let to_performance = l.to_performance();
                    let sampled = period.map(|dt| {
                        let s = l.plant.sampled(dt);
                        let sampled_spectrum = s.spectrum();
                        Sampled {
                            margins: s.all_margins(&sampled_spectrum),
                            poles: sampled_spectrum.poles,
                            phi: s.a,
                            gamma: s.b,
                        }
                    });
                    Point {
                        t,
                        q,
                        weighted_error: to_error.hinf_norm_in(&spectrum),
                        performance: to_performance.hinf_norm_in(&spectrum),
                        sigma: omega.iter().map(|w| to_error.sigma_max(*w)).collect(),
                        sigma_performance: omega.iter().map(|w| to_performance.sigma_max(*w)).collect(),
                        margins: l.plant.all_margins(&spectrum),
                        poles: spectrum.poles,
                        sampled,
                        linear: l,
                    }
                })
                .collect();
            out.push(Frozen {
                controller: c.name.clone(),
                plant: kind,
                gamma: law.certified_gamma(d),
                generated,
                dt: period,
                omega,
                points,
            });
        }
    }
    Ok(out)
}
