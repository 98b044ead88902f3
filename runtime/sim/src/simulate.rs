//! The closed-loop simulator: a plant with the arm's parametric dynamics, friction and
//! disturbances, driven by computed torque (7) or the global H∞ law (9).
//!
//! Plant: `M_p(q) q̈ + C_p(q, q̇) q̇ + G_p(q) + w = τ`, `w = F(q̇, z) + d(t)`, where the plant's
//! parameters `p` may differ from the controller's nominal model.
//!
//! The integrated state holds q, q̇, the friction states and three running integrals, so the
//! L2 norms are computed to the integrator's order, not by a sum over samples:
//! ∫|z|² dt with z = [W x; √r u], ∫|w|² dt, and ∫e_i² dt per joint.
//!
//! Integrators: fixed-step classical RK4 (the default) and adaptive Dormand–Prince 5(4).
//! RK4 suits the discontinuous Coulomb term: a fixed step never stalls where sgn(q̇) flips,
//! whereas an adaptive method shrinks its step to resolve every flip when the arm sits at rest
//! under a constant disturbance; the chattering that RK4 leaves is bounded by the step and shows
//! up in the convergence test. sgn(0) = 0 (see [`crate::friction::sgn`]).

use crate::arm::Arm;
use crate::controller::ControllerDesign;
use crate::disturbance::{self, Signal};
use crate::friction::Friction;
use crate::integrate::{self, Stage, X};
use crate::law::Command;
pub use crate::law::{Law, Precision};
pub use crate::limits::{HardStops, Limits};
use crate::trajectory::{Reference, Trajectory};

/// Time integration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Integrator {
    /// Classical RK4 with step h [s].
    Rk4 {
        /// Step [s].
        h: f64,
    },
    /// Dormand–Prince 5(4) with error control; `h` is the initial and the output step.
    DormandPrince {
        /// Relative error tolerance.
        rtol: f64,
        /// Absolute error tolerance, on q, q̇ and the friction states.
        atol: f64,
        /// Initial and output step [s].
        h: f64,
    },
}

/// One simulation.
#[derive(Debug, Clone)]
pub struct Scenario<P, const N: usize> {
    /// Reference to track.
    pub trajectory: Trajectory<N>,
    /// Control law.
    pub law: Law,
    /// The controller design the law runs with (its gains are the generated laws' arguments).
    pub design: ControllerDesign<N>,
    /// The arithmetic the controller computes its command in: the generated f64 laws, or the
    /// arm crate's single-precision ones (then the law and the plant are called apart).
    pub precision: Precision,
    /// Per-joint friction.
    pub friction: [Friction; N],
    /// Disturbance signals, summed.
    pub disturbances: Vec<Signal<N>>,
    /// The plant's physical parameters (`Arm::NOMINAL` for a perfect model).
    pub plant: P,
    /// Torque limits of the actuators [N m] (`Arm::EFFORT`); the commanded torque is saturated
    /// at ±effort before it reaches the plant. Infinite: no limit.
    pub effort: [f64; N],
    /// Initial tracking error e(0) = q_ref(0) − q(0) [rad]; the plant starts at rest.
    pub initial_error: [f64; N],
    /// Final time [s].
    pub horizon: f64,
    /// Time integration.
    pub integrator: Integrator,
    /// Control period [s] for a sampled controller with zero-order hold; `None` = continuous.
    pub sample_period: Option<f64>,
    /// |q| and |q̇| beyond this stop the run as diverged [rad, rad/s].
    pub bound: f64,
    /// The joints' position and velocity limits (`Limits::of::<A>()`): the metrics count the
    /// time outside them.
    pub limits: Limits<N>,
    /// The position limits as hard stops in the plant (stiff spring–dampers); `None`: the plant
    /// moves freely past them.
    pub hard_stops: Option<HardStops<N>>,
}

/// The most memory a run may spend on its recorded samples [bytes].
pub const MAX_RECORDED_BYTES: usize = 1 << 30;

/// How many samples a run of `horizon` at output step `step` records (one per step and t = 0),
/// or why it may not run: more than [`MAX_RECORDED_BYTES`] of samples.
pub fn recorded_samples<const N: usize>(horizon: f64, step: f64) -> Result<usize, String> {
    let count = (horizon / step).ceil() + 1.0;
    let size = core::mem::size_of::<Sample<N>>() as f64;
    if count.is_nan() || count * size > MAX_RECORDED_BYTES as f64 {
        // A horizon of hundreds of digits prints as 1e300.
        let shown = if horizon < 1e9 { format!("{horizon}") } else { format!("{horizon:e}") };
        return Err(format!(
            "horizon {shown} s at step {step:e} s records {count:.3e} samples ({:.3e} bytes), more than the {} MiB \
             a run may hold; lengthen the step or shorten the horizon",
            count * size,
            MAX_RECORDED_BYTES >> 20
        ));
    }
    Ok(count as usize)
}

/// How many steps `h` make `period`, when that is a whole number (>= 1), to 1e-9 relative.
#[must_use]
pub fn whole_steps(period: f64, h: f64) -> Option<usize> {
    let k = (period / h).round();
    (k >= 1.0 && (k * h - period).abs() <= 1e-9 * period).then_some(k as usize)
}

/// A recorded sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample<const N: usize> {
    /// Time [s].
    pub t: f64,
    /// Joint positions [rad].
    pub q: [f64; N],
    /// Joint velocities [rad/s].
    pub qd: [f64; N],
    /// Reference positions [rad].
    pub q_ref: [f64; N],
    /// Tracking error q_ref − q [rad].
    pub e: [f64; N],
    /// Velocity error q̇_ref − q̇ [rad/s].
    pub ed: [f64; N],
    /// Applied torque: computed torque plus u, saturated at the scenario's effort [N m].
    pub tau: [f64; N],
    /// H∞ auxiliary input, zero under computed torque [N m].
    pub u: [f64; N],
    /// Disturbance w, friction plus signals [N m].
    pub w: [f64; N],
    /// The friction part of w [N m].
    pub friction: [f64; N],
}

/// Per-joint metrics of a run, and its empirical attenuation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Metrics<const N: usize> {
    /// max |e| over the samples [rad].
    pub max_e: [f64; N],
    /// max |ė| over the samples [rad/s].
    pub max_ed: [f64; N],
    /// sqrt(∫ e² dt) [rad √s].
    pub l2_e: [f64; N],
    /// sqrt(∫ e² dt / T) [rad].
    pub rms_e: [f64; N],
    /// max |τ| over the samples [N m].
    pub peak_tau: [f64; N],
    /// Fraction of the samples at which the joint's torque was saturated at its effort limit.
    pub saturated: [f64; N],
    /// Fraction of the samples at which the joint was outside its position range.
    pub outside_range: [f64; N],
    /// Fraction of the samples at which the joint's |q̇| exceeded its velocity limit.
    pub over_velocity: [f64; N],
    /// ‖z‖₂ = sqrt(∫ |z|² dt).
    pub z_l2: f64,
    /// The performance part of z: ‖W x‖₂ = sqrt(∫ |W x|² dt).
    pub z_x_l2: f64,
    /// The control part of z: ‖√r u‖₂ = sqrt(∫ r |u|² dt); ‖z‖₂² = ‖W x‖₂² + ‖√r u‖₂².
    pub z_u_l2: f64,
    /// ‖w‖₂ = sqrt(∫ |w|² dt).
    pub w_l2: f64,
}

impl<const N: usize> Metrics<N> {
    /// ‖z‖₂ / ‖w‖₂ (0 when there is no disturbance).
    pub fn attenuation(&self) -> f64 {
        if self.w_l2 > 0.0 { self.z_l2 / self.w_l2 } else { 0.0 }
    }
}

/// A finished run.
#[derive(Debug, Clone)]
pub struct Run<const N: usize> {
    /// Samples at t = 0 and after every output step h.
    pub samples: Vec<Sample<N>>,
    /// Metrics over the whole run.
    pub metrics: Metrics<N>,
    /// Integrator steps taken (accepted steps for Dormand–Prince).
    pub steps: usize,
}

/// Why a run stopped early.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum SimError {
    /// A state became non-finite, or |q| or |q̇| exceeded [`Scenario::bound`].
    #[error("diverged at t = {t:.6} s: {what} (q = {q:?}, qd = {qd:?}); likely cause: {cause}")]
    Diverged {
        /// Time of the failed check [s].
        t: f64,
        /// Which check failed.
        what: String,
        /// Joint positions then [rad].
        q: Vec<f64>,
        /// Joint velocities then [rad/s].
        qd: Vec<f64>,
        /// The likely cause, guessed from the scenario.
        cause: String,
    },
    /// The scenario was rejected before integrating; the message says why.
    #[error("invalid scenario: {0}")]
    Invalid(String),
    /// Dormand–Prince could not meet its tolerances: its step shrank to round-off level.
    #[error(
        "step size underflow at t = {t:.6} s (h = {h:e}): the tolerances cannot be met; loosen rtol/atol or use RK4"
    )]
    StepUnderflow {
        /// Time reached [s].
        t: f64,
        /// The step it shrank to [s].
        h: f64,
    },
}

/// How the simulator evaluates a continuous law and the plant at an integrator stage.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Evaluation {
    /// The arm's fused `closed_loop_*` function: law, saturation and plant in one generated call
    /// (where the controller's model is the arm's and it runs in f64; otherwise as
    /// [`Evaluation::Separate`]).
    #[default]
    Fused,
    /// The law's functions and the plant's `forward_dynamics_param` called one after the other:
    /// the reference the fused path is tested and measured against.
    Separate,
}

struct Model<'a, A: Arm<N>, const N: usize> {
    s: &'a Scenario<A::Params, N>,
    evaluation: Evaluation,
    _arm: core::marker::PhantomData<A>,
}

impl<A: Arm<N>, const N: usize> Model<'_, A, N> {
    fn reference(&self, t: f64, left: bool) -> Reference<N> {
        if left { self.s.trajectory.at_left(t) } else { self.s.trajectory.at(t) }
    }

    fn command(&self, t: f64, q: &[f64; N], qd: &[f64; N]) -> Command<N> {
        self.command_for(&self.s.trajectory.at(t), q, qd)
    }

    /// The controller's output for reference `r` (evaluated once by the caller), saturated.
    fn command_for(&self, r: &Reference<N>, q: &[f64; N], qd: &[f64; N]) -> Command<N> {
        let c = self.s.law.command_in::<A, N>(self.s.precision, &self.s.design, r, q, qd);
        Command { tau: self.saturate(c.tau), u: c.u }
    }

    /// The torque the actuators deliver: the command clamped to ±effort per joint.
    fn saturate(&self, tau: [f64; N]) -> [f64; N] {
        core::array::from_fn(|i| tau[i].clamp(-self.s.effort[i], self.s.effort[i]))
    }

    /// w = friction + disturbances.
    fn disturbance(&self, t: f64, x: &X<N>) -> [f64; N] {
        let d = disturbance::total(&self.s.disturbances, t);
        let f = self.friction(x);
        core::array::from_fn(|i| d[i] + f[i])
    }

    /// The friction torque of every joint.
    fn friction(&self, x: &X<N>) -> [f64; N] {
        core::array::from_fn(|i| self.s.friction[i].torque(x.qd[i], x.f[i]))
    }

    /// ẋ and the command it ran with, given the command (held) or not (computed here). `left`:
    /// the stage sits at the end of its step and takes the reference's left limit there.
    fn eval(&self, t: f64, x: &X<N>, held: Option<&Command<N>>, left: bool) -> (X<N>, Command<N>) {
        let r = self.reference(t, left);
        let w = self.disturbance(t, x);
        let stop = match &self.s.hard_stops {
            Some(h) => h.torque(&self.s.limits, &x.q, &x.qd),
            None => [0.0; N],
        };
        let fused = match (held, self.evaluation) {
            (None, Evaluation::Fused) if self.s.precision == Precision::F64 => {
                let ext: [f64; N] = core::array::from_fn(|i| stop[i] - w[i]);
                self.s.law.closed_loop::<A, N>(&self.s.design, &r, &x.q, &x.qd, &ext, &self.s.effort, &self.s.plant)
            }
            _ => None,
        };
        let (qdd, cmd) = fused.unwrap_or_else(|| {
            let cmd = match held {
                Some(c) => *c,
                None => self.command_for(&r, &x.q, &x.qd),
            };
            let net: [f64; N] = core::array::from_fn(|i| cmd.tau[i] - w[i] + stop[i]);
            (A::forward_dynamics_param(&x.q, &x.qd, &net, &self.s.plant), cmd)
        });
        let e: [f64; N] = core::array::from_fn(|i| r.q[i] - x.q[i]);
        let ed: [f64; N] = core::array::from_fn(|i| r.qd[i] - x.qd[i]);
        let u2: f64 = cmd.u.iter().map(|v| v * v).sum();
        let rate = X {
            q: x.qd,
            qd: qdd,
            f: core::array::from_fn(|i| self.s.friction[i].state_rate(x.qd[i], x.f[i])),
            jz: self.s.design.weighted_error_sq(&e, &ed) + self.s.law.weight(&self.s.design) * u2,
            jw: w.iter().map(|v| v * v).sum(),
            jzu: self.s.law.weight(&self.s.design) * u2,
            je: core::array::from_fn(|i| e[i] * e[i]),
        };
        (rate, cmd)
    }

    fn sample(&self, t: f64, x: &X<N>, held: Option<&Command<N>>) -> Sample<N> {
        let r = self.s.trajectory.at(t);
        let cmd = held.copied().unwrap_or_else(|| self.command_for(&r, &x.q, &x.qd));
        Sample {
            t,
            q: x.q,
            qd: x.qd,
            q_ref: r.q,
            e: core::array::from_fn(|i| r.q[i] - x.q[i]),
            ed: core::array::from_fn(|i| r.qd[i] - x.qd[i]),
            tau: cmd.tau,
            u: cmd.u,
            w: self.disturbance(t, x),
            friction: self.friction(x),
        }
    }

    fn check(&self, t: f64, x: &X<N>) -> Result<(), SimError> {
        let bad = x.q.iter().chain(&x.qd).chain(&x.f).any(|v| !v.is_finite());
        let out = x.q.iter().chain(&x.qd).any(|v| v.abs() > self.s.bound);
        if !(bad || out) {
            return Ok(());
        }
        let what = if bad {
            "a state became NaN or infinite".to_owned()
        } else {
            format!("|q| or |qd| exceeded {}", self.s.bound)
        };
        let rk4_step = match self.s.integrator {
            Integrator::Rk4 { h } => Some(h),
            Integrator::DormandPrince { .. } => None,
        };
        // A sampled loop that diverges is first of all sampled too slowly: the integrator step is
        // at most the period, and the held command is what is stale.
        let cause = if let Some(p) = self.s.sample_period {
            format!(
                "the control period {p} s is too long for this loop (the command is held between samples): \
                 shorten the control period, or weaken the loop (lower gains, larger r)"
            )
        } else if let Some(h) = rk4_step
            && h > 1e-3
        {
            format!("the step h = {h} s is too large for this plant; try h <= 1e-3")
        } else if let Some(hint) = rk4_step.and_then(|h| self.s.law.stiffness_hint(h)) {
            hint
        } else if self.s.plant != A::NOMINAL {
            "the plant's parameters are too far from the controller's model".to_owned()
        } else {
            "a disturbance or friction torque larger than the controller can reject".to_owned()
        };
        Err(SimError::Diverged { t, what, q: x.q.to_vec(), qd: x.qd.to_vec(), cause })
    }
}

impl<A: Arm<N>, const N: usize> Model<'_, A, N> {
    /// ẋ at an integrator stage: the first stage may reuse the rate at (t, x) the caller
    /// already has (`first`, computed with the command the sample at t records); a held command
    /// of a sampled controller serves every stage; the stage at the end of the step takes the
    /// reference's left limit there.
    fn stage_rate(&self, t: f64, x: &X<N>, stage: Stage, held: Option<&Command<N>>, first: Option<&X<N>>) -> X<N> {
        match (stage, first) {
            (Stage::First, Some(k1)) if held.is_none() => *k1,
            (Stage::First | Stage::Inner, _) => self.eval(t, x, held, false).0,
            (Stage::End, _) => self.eval(t, x, held, true).0,
        }
    }
}

/// Run a scenario for arm `A`.
pub fn simulate<A: Arm<N>, const N: usize>(s: &Scenario<A::Params, N>) -> Result<Run<N>, SimError> {
    let (samples, metrics, steps) = run::<A, N>(s, true, Evaluation::Fused)?;
    Ok(Run { samples, metrics, steps })
}

/// [`simulate`] without keeping the samples: the same metrics, bit for bit, and the number of
/// steps, in constant memory (the Monte Carlo sweep's runs).
pub fn simulate_metrics<A: Arm<N>, const N: usize>(
    s: &Scenario<A::Params, N>,
) -> Result<(Metrics<N>, usize), SimError> {
    simulate_metrics_with::<A, N>(s, Evaluation::Fused)
}

/// [`simulate_metrics`] with the law and the plant evaluated as `evaluation` says (the
/// benchmarks and the tests compare the two).
pub fn simulate_metrics_with<A: Arm<N>, const N: usize>(
    s: &Scenario<A::Params, N>,
    evaluation: Evaluation,
) -> Result<(Metrics<N>, usize), SimError> {
    let (_, metrics, steps) = run::<A, N>(s, false, evaluation)?;
    Ok((metrics, steps))
}

/// Integrate `s`, feeding every output sample to the metrics and keeping it if `keep`: the
/// samples (empty unless kept), the metrics and the number of steps.
fn run<A: Arm<N>, const N: usize>(
    s: &Scenario<A::Params, N>,
    keep: bool,
    evaluation: Evaluation,
) -> Result<Integrated<N>, SimError> {
    let h = match s.integrator {
        Integrator::Rk4 { h } | Integrator::DormandPrince { h, .. } => h,
    };
    if !(h > 0.0 && h.is_finite() && s.horizon > 0.0 && s.horizon.is_finite()) {
        return Err(SimError::Invalid(format!("step {h} and horizon {} must be finite and > 0", s.horizon)));
    }
    if keep {
        recorded_samples::<N>(s.horizon, h).map_err(SimError::Invalid)?;
    }
    if let Some(why) = s.precision.unavailable::<A, N>(s.law, &s.design) {
        return Err(SimError::Invalid(why));
    }
    let steps_per_sample = match s.sample_period {
        None => None,
        Some(period) => Some(whole_steps(period, h).ok_or_else(|| {
            SimError::Invalid(format!("the control period {period} s must be a whole number of steps h = {h} s"))
        })?),
    };
    let m = Model::<A, N> { s, evaluation, _arm: core::marker::PhantomData };
    let r0 = s.trajectory.at(0.0);
    let mut x = X {
        q: core::array::from_fn(|i| r0.q[i] - s.initial_error[i]),
        qd: [0.0; N],
        f: [0.0; N],
        jz: 0.0,
        jw: 0.0,
        jzu: 0.0,
        je: [0.0; N],
    };
    let mut t = 0.0;
    let mut held: Option<Command<N>> = steps_per_sample.map(|_| m.command(0.0, &x.q, &x.qd));
    let mut peaks = Peaks::<N>::new(s.effort, s.limits);
    let mut samples = Vec::new();
    let mut record = |sample: Sample<N>| {
        peaks.add(&sample);
        if keep {
            samples.push(sample);
        }
    };
    // A continuous law's evaluation at (t, x) under RK4 serves twice: the sample at t records its
    // command, and the first stage of the step from t is its rate (both at the same state and
    // reference, its right limit), so it is computed once.
    let rk4 = matches!(s.integrator, Integrator::Rk4 { .. });
    let mut now = (rk4 && steps_per_sample.is_none()).then(|| m.eval(t, &x, None, false));
    record(m.sample(t, &x, held.as_ref().or(now.as_ref().map(|(_, c)| c))));
    let mut steps = 0usize;
    let n_steps = (s.horizon / h).round() as usize;
    match s.integrator {
        Integrator::Rk4 { .. } => {
            for k in 0..n_steps {
                if let Some(every) = steps_per_sample
                    && k % every == 0
                {
                    held = Some(m.command(t, &x.q, &x.qd));
                }
                let first = now.as_ref().map(|(k1, _)| k1);
                x = integrate::rk4(|t, x, stage| m.stage_rate(t, x, stage, held.as_ref(), first), t, &x, h);
                t = (k + 1) as f64 * h;
                steps += 1;
                m.check(t, &x)?;
                if steps_per_sample.is_none() {
                    now = Some(m.eval(t, &x, None, false));
                }
                record(m.sample(t, &x, held.as_ref().or(now.as_ref().map(|(_, c)| c))));
            }
        }
        Integrator::DormandPrince { rtol, atol, .. } => {
            if steps_per_sample.is_some() {
                return Err(SimError::Invalid("a sampled controller needs the fixed-step RK4 integrator".to_owned()));
            }
            // Integrate between output times k h with adaptive inner steps.
            let mut dt = h;
            for k in 0..n_steps {
                let t_out = (k + 1) as f64 * h;
                while t < t_out {
                    let step = dt.min(t_out - t);
                    let (xn, err) =
                        integrate::dopri(|t, x, stage| m.stage_rate(t, x, stage, None, None), t, &x, step, rtol, atol);
                    if err <= 1.0 {
                        x = xn;
                        t += step;
                        steps += 1;
                        m.check(t, &x)?;
                    }
                    let factor = if err == 0.0 { 5.0 } else { (0.9 * err.powf(-0.2)).clamp(0.2, 5.0) };
                    dt = step * factor;
                    if dt < 1e-14 * t_out.max(1.0) {
                        return Err(SimError::StepUnderflow { t, h: dt });
                    }
                }
                t = t_out;
                record(m.sample(t, &x, None));
            }
        }
    }
    let metrics = peaks.metrics(&x, s.horizon);
    Ok((samples, metrics, steps))
}

/// What [`run`] returns: the kept samples, the metrics and the number of steps.
type Integrated<const N: usize> = (Vec<Sample<N>>, Metrics<N>, usize);

/// The metrics that need every output sample, accumulated as the samples come.
struct Peaks<const N: usize> {
    effort: [f64; N],
    limits: Limits<N>,
    outside: [usize; N],
    fast: [usize; N],
    max_e: [f64; N],
    max_ed: [f64; N],
    peak_tau: [f64; N],
    at_limit: [usize; N],
    count: usize,
}

impl<const N: usize> Peaks<N> {
    fn new(effort: [f64; N], limits: Limits<N>) -> Self {
        Peaks {
            effort,
            limits,
            outside: [0; N],
            fast: [0; N],
            max_e: [0.0; N],
            max_ed: [0.0; N],
            peak_tau: [0.0; N],
            at_limit: [0; N],
            count: 0,
        }
    }

    fn add(&mut self, s: &Sample<N>) {
        for i in 0..N {
            self.max_e[i] = self.max_e[i].max(s.e[i].abs());
            self.max_ed[i] = self.max_ed[i].max(s.ed[i].abs());
            self.peak_tau[i] = self.peak_tau[i].max(s.tau[i].abs());
            self.at_limit[i] += usize::from(s.tau[i].abs() >= self.effort[i]);
            self.outside[i] += usize::from(!self.limits.contains(i, s.q[i]));
            self.fast[i] += usize::from(s.qd[i].abs() > self.limits.velocity[i]);
        }
        self.count += 1;
    }

    fn metrics(&self, x: &X<N>, horizon: f64) -> Metrics<N> {
        Metrics {
            max_e: self.max_e,
            max_ed: self.max_ed,
            l2_e: core::array::from_fn(|i| x.je[i].max(0.0).sqrt()),
            rms_e: core::array::from_fn(|i| (x.je[i].max(0.0) / horizon).sqrt()),
            peak_tau: self.peak_tau,
            saturated: core::array::from_fn(|i| self.at_limit[i] as f64 / self.count.max(1) as f64),
            outside_range: core::array::from_fn(|i| self.outside[i] as f64 / self.count.max(1) as f64),
            over_velocity: core::array::from_fn(|i| self.fast[i] as f64 / self.count.max(1) as f64),
            z_l2: x.jz.max(0.0).sqrt(),
            z_x_l2: (x.jz - x.jzu).max(0.0).sqrt(),
            z_u_l2: x.jzu.max(0.0).sqrt(),
            w_l2: x.jw.max(0.0).sqrt(),
        }
    }
}

/// Write samples as CSV, one column per quantity and joint, each headed with its unit: `t [s]`,
/// then q, qd, q_ref, e, ed [rad, rad/s], tau, u, w [N m] per joint. A joint is named by
/// `names` (`q_shoulder_pan_joint [rad]`, see [`crate::arm::joint_names`]) or, where it has no
/// name, numbered from 1 (`q1 [rad]`).
pub fn write_csv<const N: usize>(
    samples: &[Sample<N>],
    names: &[Option<&str>; N],
    out: &mut impl std::io::Write,
) -> std::io::Result<()> {
    let mut header = vec!["t [s]".to_owned()];
    for (what, unit) in [
        ("q", "rad"),
        ("qd", "rad/s"),
        ("q_ref", "rad"),
        ("e", "rad"),
        ("ed", "rad/s"),
        ("tau", "N m"),
        ("u", "N m"),
        ("w", "N m"),
    ] {
        header.extend(names.iter().enumerate().map(|(j, name)| match name {
            Some(n) => format!("{what}_{n} [{unit}]"),
            None => format!("{what}{} [{unit}]", j + 1),
        }));
    }
    writeln!(out, "{}", header.join(","))?;
    for s in samples {
        let mut row = vec![format!("{:.6}", s.t)];
        for v in [&s.q, &s.qd, &s.q_ref, &s.e, &s.ed, &s.tau, &s.u, &s.w] {
            row.extend(v.iter().map(|x| format!("{x:.9e}")));
        }
        writeln!(out, "{}", row.join(","))?;
    }
    Ok(())
}
