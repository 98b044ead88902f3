//! Numbers the study report computes from the arm and the runs, true for any arm: the closed
//! loop's steady state under a constant disturbance and its poles there, the frozen-configuration
//! worst-case gain that measures how tight the certificate is, the scale of M(q), and the size of
//! the auxiliary input against the computed-torque feedback.
//!
//! Everything is computed from the generated functions of the [`Arm`] trait with the design the
//! loop runs ([`ControllerDesign`]), not from constants of one arm: K_p and K_v are read off
//! `computed_torque` (linear in e and ė at q̇ = 0), the auxiliary gain off `hinf_auxiliary`
//! (linear in e, ė at fixed q), and W from the design.

use nalgebra::{Complex, DMatrix, DVector, SymmetricEigen};

use crate::arm::Arm;
use crate::controller::ControllerDesign;
use crate::law::Law;
use crate::linear::{Loop, StateSpace, sorted_eigenvalues};
use crate::simulate::Sample;
use crate::trajectory::{Reference, Trajectory};

/// The closed loop's error dynamics ẋ = f(x), x = [e; ė], holding the reference at `q_f` at rest
/// (q̇_ref = q̈_ref = 0) under the constant disturbance `td`, on the simulated plant `plant`,
/// friction-free. The plant is `M_p q̈ + C_p q̇ + G_p + w = τ` as in [`crate::simulate`].
fn error_rate<A: Arm<N>, const N: usize>(
    law: Law,
    d: &ControllerDesign<N>,
    plant: &A::Params,
    q_f: &[f64; N],
    td: &[f64; N],
    x: &[f64],
) -> Vec<f64> {
    let e: [f64; N] = core::array::from_fn(|i| x[i]);
    let ed: [f64; N] = core::array::from_fn(|i| x[N + i]);
    let q: [f64; N] = core::array::from_fn(|i| q_f[i] - e[i]);
    let qd: [f64; N] = core::array::from_fn(|i| -ed[i]);
    let reference = Reference { q: *q_f, qd: [0.0; N], qdd: [0.0; N] };
    let tau = law.command::<A, N>(d, &reference, &q, &qd).tau;
    let net: [f64; N] = core::array::from_fn(|i| tau[i] - td[i]);
    let qdd = A::forward_dynamics_param(&q, &qd, &net, plant);
    // ė' = q̈_ref − q̈ = −q̈.
    ed.iter().copied().chain(qdd.iter().map(|a| -a)).collect()
}

/// The steady state of one law at the end of the reference, and the closed loop's poles there.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyState<const N: usize> {
    /// The equilibrium tracking error e = q_f − q under the constant disturbance [rad].
    pub e: [f64; N],
    /// Eigenvalues of the closed loop linearised at that equilibrium [1/s], sorted by real part,
    /// slowest (largest real part) first.
    pub poles: Vec<Complex<f64>>,
}

/// Poles whose real parts agree to this fraction of the extreme one are one mode for
/// [`SteadyState::slowest`] and [`SteadyState::fastest`]: the central-difference Jacobian splits
/// a double pole (computed torque's critically damped pair) by about sqrt(1e-10) of its modulus,
/// so which of such a cluster has the extreme real part is round-off.
const SAME_MODE: f64 = 1e-4;

impl<const N: usize> SteadyState<N> {
    /// The pole with the largest real part (the slowest mode when the loop is stable); of poles
    /// within [`SAME_MODE`] of it, the one with the largest imaginary part.
    #[must_use]
    pub fn slowest(&self) -> Complex<f64> {
        self.extreme(self.poles[0].re)
    }

    /// The pole with the smallest real part (the fastest mode); of poles within [`SAME_MODE`] of
    /// it, the one with the largest imaginary part.
    #[must_use]
    pub fn fastest(&self) -> Complex<f64> {
        self.extreme(self.poles[self.poles.len() - 1].re)
    }

    fn extreme(&self, re: f64) -> Complex<f64> {
        let tol = SAME_MODE * re.abs();
        self.poles
            .iter()
            .filter(|p| (p.re - re).abs() <= tol)
            .copied()
            .max_by(|a, b| a.im.total_cmp(&b.im))
            .expect("the extreme pole itself is within the tolerance")
    }
}

/// Largest Newton iteration count of [`steady_state`]; the residual is nearly linear in e, so a
/// handful suffice on every shipped arm.
const NEWTON_ITERATIONS: usize = 50;

/// The equilibrium error of `law` holding the reference at `q_f` under the constant disturbance
/// `td` on `plant` (friction-free), and the poles of the loop linearised there.
///
/// At rest (q̇ = 0, q̈ = 0) the plant needs τ = G_p(q) + T_d, so e solves
/// `computed_torque(q_f − e, 0, q_f, 0, 0) + u(q_f − e, e, 0) − G_p(q_f − e) − T_d = 0`,
/// solved by Newton's method with a central-difference Jacobian. With the controller's own model
/// this is `M(q)(K_p e) + u = T_d`, i.e. e ≈ (K_p + (1/r) M⁻¹P₂₁)⁻¹ M⁻¹ T_d for small e.
/// The poles are the eigenvalues of the central-difference Jacobian of the error dynamics.
pub fn steady_state<A: Arm<N>, const N: usize>(
    law: Law,
    d: &ControllerDesign<N>,
    plant: &A::Params,
    q_f: &[f64; N],
    td: &[f64; N],
) -> Result<SteadyState<N>, String> {
    let residual = |e: &DVector<f64>| -> DVector<f64> {
        let x: Vec<f64> = e.iter().copied().chain(core::iter::repeat_n(0.0, N)).collect();
        // At q̇ = 0 the acceleration is M_p⁻¹ (τ − G_p − T_d); its zero is the equilibrium. Using
        // the torque balance directly keeps the residual in N·m, well scaled for the tolerance.
        let rate = error_rate::<A, N>(law, d, plant, q_f, td, &x);
        let q: [f64; N] = core::array::from_fn(|i| q_f[i] - e[i]);
        let m = A::mass_matrix_param(&q, plant);
        DVector::from_iterator(N, (0..N).map(|i| (0..N).map(|j| -m[i][j] * rate[N + j]).sum::<f64>()))
    };
    let scale = td.iter().chain(A::gravity_param(q_f, plant).iter()).fold(1.0_f64, |a, b| a.max(b.abs()));
    let mut e = DVector::<f64>::zeros(N);
    let mut converged = false;
    for _ in 0..NEWTON_ITERATIONS {
        let r = residual(&e);
        if r.amax() <= 1e-11 * scale {
            converged = true;
            break;
        }
        let jac = jacobian(N, &|v: &[f64]| residual(&DVector::from_column_slice(v)).as_slice().to_vec(), e.as_slice());
        let Some(step) = jac.lu().solve(&r) else {
            return Err("the steady-state torque balance has a singular Jacobian".to_owned());
        };
        e -= step;
    }
    if !converged {
        return Err(format!("no steady state found in {NEWTON_ITERATIONS} Newton steps"));
    }
    let x: Vec<f64> = e.iter().copied().chain(core::iter::repeat_n(0.0, N)).collect();
    let jac = jacobian(2 * N, &|v: &[f64]| error_rate::<A, N>(law, d, plant, q_f, td, v), &x);
    let poles = sorted_eigenvalues(&jac);
    Ok(SteadyState { e: core::array::from_fn(|i| e[i]), poles })
}

/// Central-difference Jacobian of `f` at `x` (`n` outputs). The coordinates are errors in rad
/// and rad/s, of order 1 or smaller: a step of 1e-5 keeps both the truncation error (h²) and the
/// round-off (ε|f|/h) near 1e-10 relative.
fn jacobian(n: usize, f: &dyn Fn(&[f64]) -> Vec<f64>, x: &[f64]) -> DMatrix<f64> {
    let mut jac = DMatrix::<f64>::zeros(n, x.len());
    for k in 0..x.len() {
        let h = 1e-5 * x[k].abs().max(1.0);
        let mut plus = x.to_vec();
        let mut minus = x.to_vec();
        plus[k] += h;
        minus[k] -= h;
        let (fp, fm) = (f(&plus), f(&minus));
        for i in 0..n {
            jac[(i, k)] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    jac
}

/// The frozen-configuration error system of a law at `q`: ẋ = A_cl x + B w, z = C x.
struct Frozen {
    a: DMatrix<f64>,
    b: DMatrix<f64>,
    c: DMatrix<f64>,
}

/// The LTI error system with M frozen at M(q): ẋ = A x + g u − g w, A = [[0, I], [−K_p, −K_v]],
/// g = [0; −M(q)⁻¹], u = K_u x, z = [W x; √r u] (docs/hinf.md). K_p, K_v, K_u and
/// WᵀW are read off the generated functions, which are exactly linear in them.
fn frozen<A: Arm<N>, const N: usize>(law: Law, d: &ControllerDesign<N>, q: &[f64; N]) -> Frozen {
    let unit = |k: usize| -> [f64; N] { core::array::from_fn(|i| if i == k { 1.0 } else { 0.0 }) };
    let m = d.mass_matrix::<A>(q);
    let m = DMatrix::from_fn(N, N, |i, j| m[i][j]);
    let minv = m.clone().try_inverse().unwrap_or_else(|| DMatrix::from_element(N, N, f64::NAN));
    let g0 = d.inverse_dynamics::<A>(q, &[0.0; N], &[0.0; N]);
    // τ = M (K_p e + K_v ė) + G at q̇ = q̈_ref = 0, e = q_ref − q, ė = q̇_ref.
    let column = |q_ref: [f64; N], qd_ref: [f64; N]| {
        let reference = Reference { q: q_ref, qd: qd_ref, qdd: [0.0; N] };
        let tau = Law::ComputedTorque.command::<A, N>(d, &reference, q, &[0.0; N]).tau;
        &minv * DVector::from_iterator(N, (0..N).map(|i| tau[i] - g0[i]))
    };
    let mut a = DMatrix::<f64>::zeros(2 * N, 2 * N);
    for k in 0..N {
        let kp = column(core::array::from_fn(|i| q[i] + unit(k)[i]), [0.0; N]);
        let kv = column(*q, unit(k));
        a[(k, N + k)] = 1.0;
        for i in 0..N {
            a[(N + i, k)] = -kp[i];
            a[(N + i, N + k)] = -kv[i];
        }
    }
    let mut g = DMatrix::<f64>::zeros(2 * N, N);
    g.view_mut((N, 0), (N, N)).copy_from(&(-&minv));
    let mut ku = DMatrix::<f64>::zeros(N, 2 * N);
    for k in 0..2 * N {
        let (e, ed) = if k < N { (unit(k), [0.0; N]) } else { ([0.0; N], unit(k - N)) };
        let u = law.auxiliary::<A, N>(d, q, &e, &ed);
        for i in 0..N {
            ku[(i, k)] = u[i];
        }
    }
    // z's first block is W x: the design records W itself.
    let w = DMatrix::from_fn(2 * N, 2 * N, |i, j| d.w[i][j]);
    let r = law.weight(d);
    let mut c = DMatrix::<f64>::zeros(3 * N, 2 * N);
    c.view_mut((0, 0), (2 * N, 2 * N)).copy_from(&w);
    c.view_mut((2 * N, 0), (N, 2 * N)).copy_from(&(&ku * r.sqrt()));
    Frozen { a: a + &g * &ku, b: -g, c }
}

/// The largest |λ| of `law`'s error system with design `d` frozen at configuration `q` [1/s]:
/// the rate an explicit integrator's step must resolve.
pub fn fastest_rate<A: Arm<N>, const N: usize>(law: Law, d: &ControllerDesign<N>, q: &[f64; N]) -> f64 {
    sorted_eigenvalues(&frozen::<A, N>(law, d, q).a).iter().map(|p| p.norm()).fold(0.0, f64::max)
}

/// RK4's stability region reaches no farther than this from the origin in the left half-plane
/// (|1 + z + z²/2 + z³/6 + z⁴/24| ≤ 1 holds for no |z| beyond it): a step h with h |λ| above it
/// is unstable for the mode λ, whatever its direction.
pub const RK4_REACH: f64 = 2.96;

/// σ_max of C (jω I − A)⁻¹ B.
fn gain_at(f: &Frozen, omega: f64) -> f64 {
    let n = f.a.nrows();
    let s = DMatrix::<Complex<f64>>::from_fn(n, n, |i, j| Complex::new(-f.a[(i, j)], if i == j { omega } else { 0.0 }));
    let b = f.b.map(|v| Complex::new(v, 0.0));
    let Some(x) = s.lu().solve(&b) else { return f64::INFINITY };
    let h = f.c.map(|v| Complex::new(v, 0.0)) * x;
    h.singular_values().max()
}

/// Points per decade of the frequency sweep of [`frozen_gain`], before refinement.
const SWEEP_PER_DECADE: usize = 40;

/// The H∞ norm (worst-case L2 gain w → z) of `law`'s error system frozen at configuration `q`:
/// a log-spaced sweep over the band the closed loop's poles span (and ω = 0), refined around
/// the largest value by golden-section search. `None` if the frozen loop is not stable.
pub fn frozen_gain<A: Arm<N>, const N: usize>(law: Law, d: &ControllerDesign<N>, q: &[f64; N]) -> Option<f64> {
    let f = frozen::<A, N>(law, d, q);
    let poles = sorted_eigenvalues(&f.a);
    if !poles.iter().all(|p| p.re < 0.0) {
        return None;
    }
    let lo = poles.iter().map(|p| p.norm()).fold(f64::INFINITY, f64::min) * 1e-3;
    let hi = poles.iter().map(|p| p.norm()).fold(0.0, f64::max) * 1e3;
    let decades = (hi / lo).log10();
    let count = (decades * SWEEP_PER_DECADE as f64).ceil() as usize;
    let grid: Vec<f64> = (0..=count).map(|k| lo * 10f64.powf(decades * k as f64 / count as f64)).collect();
    let mut best = (gain_at(&f, 0.0), None);
    for (k, w) in grid.iter().enumerate() {
        let g = gain_at(&f, *w);
        if g > best.0 {
            best = (g, Some(k));
        }
    }
    if let Some(k) = best.1 {
        // Golden section on log ω between the neighbouring grid points.
        let (mut a, mut b) = (grid[k.saturating_sub(1)].ln(), grid[(k + 1).min(count)].ln());
        let ratio = 0.5 * (5f64.sqrt() - 1.0);
        for _ in 0..60 {
            let c = b - ratio * (b - a);
            let d = a + ratio * (b - a);
            if gain_at(&f, c.exp()) > gain_at(&f, d.exp()) {
                b = d;
            } else {
                a = c;
            }
        }
        best.0 = best.0.max(gain_at(&f, (0.5 * (a + b)).exp()));
    }
    Some(best.0)
}

/// The range [λ_min, λ_max] of the eigenvalues of the controller's M(q) over the configurations
/// `qs` [kg·m² for revolute joints].
pub fn mass_eigen_range<A: Arm<N>, const N: usize>(qs: impl Iterator<Item = [f64; N]>) -> (f64, f64) {
    let mut range = (f64::INFINITY, f64::NEG_INFINITY);
    for q in qs {
        let m = A::mass_matrix(&q);
        let eig = SymmetricEigen::new(DMatrix::from_fn(N, N, |i, j| m[i][j])).eigenvalues;
        range.0 = range.0.min(eig.min());
        range.1 = range.1.max(eig.max());
    }
    range
}

/// ‖u‖ / ‖M(q)(K_p e + K_v ė)‖ over the samples of a run: the auxiliary input against the
/// computed-torque feedback (sums over the samples, so an L2 ratio on a uniform grid). The
/// feedback is `computed_torque − inverse_dynamics(q, q̇, q̈_ref)`, exactly M(K_p e + K_v ė).
/// `None` when the feedback is round-off: at most [`ROUND_OFF`] times the computed torque itself
/// (a run without disturbance on the exact model, where e, ė, u and the feedback are all
/// round-off and their ratio means nothing).
pub fn auxiliary_ratio<A: Arm<N>, const N: usize>(
    d: &ControllerDesign<N>,
    samples: &[Sample<N>],
    trajectory: &Trajectory<N>,
) -> Option<f64> {
    let (mut uu, mut ff, mut tt) = (0.0, 0.0, 0.0);
    for s in samples {
        let r = trajectory.at(s.t);
        let tau = Law::ComputedTorque.command::<A, N>(d, &r, &s.q, &s.qd).tau;
        let rest = d.inverse_dynamics::<A>(&s.q, &s.qd, &r.qdd);
        ff += tau.iter().zip(&rest).map(|(a, b)| (a - b) * (a - b)).sum::<f64>();
        tt += tau.iter().map(|v| v * v).sum::<f64>();
        uu += s.u.iter().map(|v| v * v).sum::<f64>();
    }
    (ff > 0.0 && ff.sqrt() > ROUND_OFF * tt.sqrt()).then(|| (uu / ff).sqrt())
}

/// The feedback M(K_p e + K_v ė) is the difference of two torques of the arm's own scale (the
/// computed torque and the inverse dynamics at q̈_ref), so its round-off is a few ε times that
/// scale, not an absolute number of N·m: [`auxiliary_ratio`] treats a feedback below this share of
/// the computed torque (both as L2 sums over the run) as round-off. 1e-9 is far above ε ≈ 2e-16
/// and far below any tracking error a disturbance leaves (a T_d run's feedback is 1e-4 to 1e-2 of
/// the torque).
pub const ROUND_OFF: f64 = 1e-9;

/// A law's closed loop linearised about its reference at one instant, the configuration frozen:
/// the plant δẋ = A δx + B (δτ + w_τ) with δx = [δq; δq̇] the deviation from the reference and
/// w_τ a torque from outside, under the law's feedback δτ = K δx; the performance output is
/// z = [W x; √r u] with x = [e; ė] = −δx and u = K_u x.
#[derive(Debug, Clone, PartialEq)]
pub struct Linearised {
    /// The plant and the law's feedback (A = [[0, I], [∂q̈/∂q, ∂q̈/∂q̇]], B = [0; M_p⁻¹]).
    pub plant: Loop,
    /// The performance weight W (2n × 2n).
    pub w: DMatrix<f64>,
    /// The auxiliary input's gain K_u (n × 2n; zero for computed torque) at the law's weight.
    pub ku: DMatrix<f64>,
    /// The weight r of u in z.
    pub r: f64,
    /// Whether the law's torque saturates at the reference on some joint (its feedback is then
    /// zero there: that joint's loop is open).
    pub saturated: bool,
}

impl Linearised {
    /// The closed loop from the torque disturbance to the weighted error W x.
    #[must_use]
    pub fn to_weighted_error(&self) -> StateSpace {
        self.plant.system(self.plant.b.clone(), self.w.clone())
    }

    /// The closed loop from the torque disturbance to the certificate's z = [W x; √r u].
    #[must_use]
    pub fn to_performance(&self) -> StateSpace {
        let n2 = self.w.nrows();
        let n = self.ku.nrows();
        let mut c = DMatrix::<f64>::zeros(n2 + n, n2);
        c.view_mut((0, 0), (n2, n2)).copy_from(&self.w);
        c.view_mut((n2, 0), (n, n2)).copy_from(&(&self.ku * self.r.sqrt()));
        self.plant.system(self.plant.b.clone(), c)
    }
}

/// The Jacobian blocks a linearisation is made of, each n × n: the plant's ∂q̈/∂q and ∂q̈/∂q̇ at
/// fixed torque, its ∂q̈/∂τ = M_p⁻¹, and the law's saturated ∂τ/∂q and ∂τ/∂q̇.
#[derive(Debug, Clone, PartialEq)]
pub struct Blocks {
    /// ∂q̈/∂q of the plant at fixed torque.
    pub a_q: DMatrix<f64>,
    /// ∂q̈/∂q̇ of the plant at fixed torque.
    pub a_qd: DMatrix<f64>,
    /// ∂q̈/∂τ = M_p⁻¹.
    pub b: DMatrix<f64>,
    /// ∂τ/∂q of the law's saturated torque.
    pub k_q: DMatrix<f64>,
    /// ∂τ/∂q̇ of the law's saturated torque.
    pub k_qd: DMatrix<f64>,
    /// Whether the torque saturates on some joint.
    pub saturated: bool,
}

/// The linearisation's blocks by central differences of the law's command and the plant's
/// forward dynamics (the reference the generated Jacobians are tested against, and the way for
/// a controller whose model is not the arm's).
#[must_use]
pub fn blocks_by_differences<A: Arm<N>, const N: usize>(
    law: Law,
    d: &ControllerDesign<N>,
    plant: &A::Params,
    r: &Reference<N>,
    effort: &[f64; N],
) -> Blocks {
    let saturate = |tau: [f64; N]| -> [f64; N] { core::array::from_fn(|i| tau[i].clamp(-effort[i], effort[i])) };
    let split =
        |x: &[f64]| -> ([f64; N], [f64; N]) { (core::array::from_fn(|i| x[i]), core::array::from_fn(|i| x[N + i])) };
    let x0: Vec<f64> = r.q.iter().chain(&r.qd).copied().collect();
    let tau0 = saturate(law.command::<A, N>(d, r, &r.q, &r.qd).tau);
    let torque = |x: &[f64]| -> Vec<f64> {
        let (q, qd) = split(x);
        saturate(law.command::<A, N>(d, r, &q, &qd).tau).to_vec()
    };
    let rate = |x: &[f64]| -> Vec<f64> {
        let (q, qd) = split(x);
        A::forward_dynamics_param(&q, &qd, &tau0, plant).to_vec()
    };
    let k = jacobian(N, &torque, &x0);
    let a = jacobian(N, &rate, &x0);
    let m = A::mass_matrix_param(&r.q, plant);
    let b =
        DMatrix::from_fn(N, N, |i, j| m[i][j]).try_inverse().unwrap_or_else(|| DMatrix::from_element(N, N, f64::NAN));
    let command = law.command::<A, N>(d, r, &r.q, &r.qd).tau;
    Blocks {
        a_q: a.columns(0, N).into_owned(),
        a_qd: a.columns(N, N).into_owned(),
        b,
        k_q: k.columns(0, N).into_owned(),
        k_qd: k.columns(N, N).into_owned(),
        saturated: (0..N).any(|i| command[i].abs() > effort[i]),
    }
}

/// The linearisation's blocks from the arm's generated closed-loop Jacobian at the reference
/// `r` (no torque from outside): the plant's ∂q̈/∂x at fixed torque is the loop's minus
/// M_p⁻¹ ∂τ/∂x. `None` where the controller's model is not the arm's (see
/// [`Law::closed_loop_jacobian`]).
#[must_use]
pub fn blocks_generated<A: Arm<N>, const N: usize>(
    law: Law,
    d: &ControllerDesign<N>,
    plant: &A::Params,
    r: &Reference<N>,
    effort: &[f64; N],
) -> Option<Blocks> {
    let j = law.closed_loop_jacobian::<A, N>(d, r, &r.q, &r.qd, &[0.0; N], effort, plant)?;
    let m = |x: &[[f64; N]; N]| DMatrix::from_fn(N, N, |i, k| x[i][k]);
    let (b, k_q, k_qd) = (m(&j.dqdd_dtau), m(&j.dtau_dq), m(&j.dtau_dqd));
    let command = law.command::<A, N>(d, r, &r.q, &r.qd).tau;
    Some(Blocks {
        a_q: m(&j.dqdd_dq) - &b * &k_q,
        a_qd: m(&j.dqdd_dqd) - &b * &k_qd,
        b,
        k_q,
        k_qd,
        saturated: (0..N).any(|i| command[i].abs() > effort[i]),
    })
}

/// The linearisation of `law` with design `d` on `plant` about the reference sample `r` (the
/// arm on its reference, no torque from outside, torques saturated at ±`effort`), from `blocks`.
#[must_use]
pub fn linearise<A: Arm<N>, const N: usize>(
    law: Law,
    d: &ControllerDesign<N>,
    q: &[f64; N],
    blocks: &Blocks,
) -> Linearised {
    let mut a = DMatrix::<f64>::zeros(2 * N, 2 * N);
    a.view_mut((0, N), (N, N)).fill_with_identity();
    a.view_mut((N, 0), (N, N)).copy_from(&blocks.a_q);
    a.view_mut((N, N), (N, N)).copy_from(&blocks.a_qd);
    let mut b = DMatrix::<f64>::zeros(2 * N, N);
    b.view_mut((N, 0), (N, N)).copy_from(&blocks.b);
    let mut k = DMatrix::<f64>::zeros(N, 2 * N);
    k.view_mut((0, 0), (N, N)).copy_from(&blocks.k_q);
    k.view_mut((0, N), (N, N)).copy_from(&blocks.k_qd);
    // u is linear in (e, ė) at fixed q: its columns at unit errors are K_u, exactly.
    let unit = |k: usize| -> [f64; N] { core::array::from_fn(|i| if i == k { 1.0 } else { 0.0 }) };
    let mut ku = DMatrix::<f64>::zeros(N, 2 * N);
    for c in 0..2 * N {
        let (e, ed) = if c < N { (unit(c), [0.0; N]) } else { ([0.0; N], unit(c - N)) };
        let u = law.auxiliary::<A, N>(d, q, &e, &ed);
        for i in 0..N {
            ku[(i, c)] = u[i];
        }
    }
    Linearised {
        plant: Loop { a, b, k, dt: None },
        w: DMatrix::from_fn(2 * N, 2 * N, |i, j| d.w[i][j]),
        ku,
        r: law.weight(d),
        saturated: blocks.saturated,
    }
}
