//! Physical properties of the generated dynamics at seeded random states, nominal and for
//! perturbed plants (the `*_param` functions). They are independent of CasADi: a sign error in
//! the derivation breaks at least one of them.
//!
//! No tolerance here is a fixed number. Each is derived from the arm at hand:
//!
//! - identities evaluated in floating point allow [`ROUND`] relative to the magnitudes of the
//!   terms that are summed (so cancellation is accounted for), times the condition number of M
//!   where a solve is involved;
//! - finite-difference checks use the step h = ε^(1/3) / ω that balances truncation (∝ h² ω³)
//!   against rounding (∝ ε / h), whose error is about ε^(2/3) ω times the function's scale, with
//!   ω the fastest rate at which the arm's link angles change;
//! - the energy check integrates at steps set from the arm's fastest natural rate, requires the
//!   drift to shrink like RK4's h⁴, and bounds it by RK4's global error (ω h)⁴ ω T.

use hinfgen_core::Rng;
use hinfgen_core::vec::{is_positive_definite, mat_vec, norm_inf, rel_err};
use hinfgen_generated::{Arm, ParamSet};

use crate::integrate::{State, rk4_step};

/// Random states per check.
pub const STATES: usize = 100;

/// Rounding budget of one generated straight-line function, relative to the magnitudes it
/// combines: a backward-error bound of (number of operations along a path) × ε, with room for
/// the largest arms (n = 10: paths of a few thousand operations).
pub const ROUND: f64 = 1e4 * f64::EPSILON;

/// Fraction by which a perturbed plant's parameters differ from the nominal ones (uniform).
pub const PERTURBATION: f64 = 0.3;

fn rng_for<A: Arm<N>, const N: usize>(salt: u64) -> Rng {
    let name_hash =
        A::NAME.bytes().fold(0xcbf2_9ce4_8422_2325_u64, |h, b| (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3));
    Rng::new(name_hash ^ salt)
}

fn random_state<const N: usize>(rng: &mut Rng) -> ([f64; N], [f64; N]) {
    (rng.vector(-std::f64::consts::PI, std::f64::consts::PI), rng.vector(-3.0, 3.0))
}

/// A plant that differs from the nominal model: each link's block of each parameter (a mass, a
/// length, a centre-of-mass vector, an inertia tensor) scaled by 1 ± [`PERTURBATION`].
pub fn perturbed<P: ParamSet>(rng: &mut Rng, nominal: &P) -> P {
    nominal.scaled(&mut |_, _| rng.uniform(1.0 - PERTURBATION, 1.0 + PERTURBATION))
}

fn max_abs<const N: usize>(m: &[[f64; N]; N]) -> f64 {
    m.iter().flatten().fold(0.0, |a, b| a.max(b.abs()))
}

/// The fastest rate [rad/s] at which any absolute link angle changes at joint velocities `qd`.
fn angle_rate<A: Arm<N>, const N: usize>(qd: &[f64; N]) -> f64 {
    if A::RELATIVE_ANGLES { qd.iter().map(|x| x.abs()).sum() } else { norm_inf(qd) }
}

/// Gravity torque scale [N m]: total mass × g × reach (the range of the potential energy), the
/// reach of the nominal arm grown by [`PERTURBATION`] for a perturbed planar arm's lengths.
fn torque_scale<A: Arm<N>, const N: usize>(p: &A::Params) -> f64 {
    p.total_mass() * A::GRAVITY.max(1.0) * A::REACH * (1.0 + PERTURBATION)
}

/// M⁻¹ x through forward dynamics at rest: FD(q, 0, x + G) = M⁻¹ x.
fn m_inv<A: Arm<N>, const N: usize>(q: &[f64; N], p: &A::Params, x: &[f64; N]) -> [f64; N] {
    let g = A::gravity_param(q, p);
    A::forward_dynamics_param(q, &[0.0; N], &core::array::from_fn(|i| x[i] + g[i]), p)
}

/// Largest |eigenvalue| of a linear map by power iteration (the map's spectral radius).
fn spectral_radius<const N: usize>(mut x: [f64; N], f: impl Fn(&[f64; N]) -> [f64; N]) -> f64 {
    let mut radius: f64 = 0.0;
    for _ in 0..60 {
        let norm = norm_inf(&x);
        if norm == 0.0 {
            return radius;
        }
        let y = f(&core::array::from_fn(|i| x[i] / norm));
        radius = radius.max(norm_inf(&y));
        x = y;
    }
    radius
}

/// κ(M) = λ_max / λ_min of the SPD mass matrix.
fn condition<A: Arm<N>, const N: usize>(q: &[f64; N], p: &A::Params) -> f64 {
    let m = A::mass_matrix_param(q, p);
    let start: [f64; N] = core::array::from_fn(|i| 1.0 + 0.1 * i as f64);
    let lambda_max = spectral_radius(start, |x| mat_vec(&m, x));
    let inv_lambda_min = spectral_radius(start, |x| m_inv::<A, N>(q, p, x));
    // Power iteration in the ∞-norm over- or under-estimates by at most a factor N each way.
    (lambda_max * inv_lambda_min * N as f64).max(1.0)
}

/// M(q) = M(q)ᵀ ≻ 0.
pub fn mass_matrix_spd<A: Arm<N>, const N: usize>(salt: u64) {
    let mut rng = rng_for::<A, N>(salt);
    for _ in 0..STATES {
        let (q, _) = random_state::<N>(&mut rng);
        let p = perturbed(&mut rng, &A::NOMINAL);
        for m in [A::mass_matrix(&q), A::mass_matrix_param(&q, &p)] {
            let tol = ROUND * max_abs(&m);
            for i in 0..N {
                for j in 0..N {
                    assert!((m[i][j] - m[j][i]).abs() <= tol, "{}: M not symmetric at {q:?}", A::NAME);
                }
            }
            assert!(is_positive_definite(&m), "{}: M not positive definite at {q:?}: {m:?}", A::NAME);
        }
    }
}

/// Ṁ − 2C is skew-symmetric; Ṁ by central differences along q̇.
pub fn mdot_minus_2c_skew<A: Arm<N>, const N: usize>(salt: u64) {
    let mut rng = rng_for::<A, N>(salt);
    let eps23 = f64::EPSILON.powf(2.0 / 3.0);
    for _ in 0..STATES {
        let (q, qd) = random_state::<N>(&mut rng);
        let p = perturbed(&mut rng, &A::NOMINAL);
        let omega = angle_rate::<A, N>(&qd).max(1.0);
        let h = f64::EPSILON.cbrt() / omega;
        let qp: [f64; N] = core::array::from_fn(|i| q[i] + h * qd[i]);
        let qm: [f64; N] = core::array::from_fn(|i| q[i] - h * qd[i]);
        let (mp, mm) = (A::mass_matrix_param(&qp, &p), A::mass_matrix_param(&qm, &p));
        let c = A::coriolis_matrix_param(&q, &qd, &p);
        let m = A::mass_matrix_param(&q, &p);
        // ε^(2/3) ω |M| from the difference quotient, with a factor 100 for its constants.
        let tol = 100.0 * eps23 * omega * max_abs(&m) + ROUND * max_abs(&c);
        for i in 0..N {
            for j in 0..N {
                let nij = (mp[i][j] - mm[i][j]) / (2.0 * h) - 2.0 * c[i][j];
                let nji = (mp[j][i] - mm[j][i]) / (2.0 * h) - 2.0 * c[j][i];
                assert!(
                    (nij + nji).abs() <= tol,
                    "{}: (Ṁ − 2C) not skew at q={q:?} qd={qd:?}: N[{i}][{j}] + N[{j}][{i}] = {:e} > {tol:e}",
                    A::NAME,
                    nij + nji
                );
            }
        }
    }
}

/// C q̇ = ID(q, q̇, 0) − G, and C(q, q̇) q̇ agrees with coriolis_vector.
pub fn coriolis_consistency<A: Arm<N>, const N: usize>(salt: u64) {
    let mut rng = rng_for::<A, N>(salt);
    for _ in 0..STATES {
        let (q, qd) = random_state::<N>(&mut rng);
        let id0 = A::inverse_dynamics(&q, &qd, &[0.0; N]);
        let g = A::gravity(&q);
        let cqd = A::coriolis_vector(&q, &qd);
        let tol = ROUND * (norm_inf(&cqd) + norm_inf(&g));
        for i in 0..N {
            let err = (cqd[i] - (id0[i] - g[i])).abs();
            assert!(err <= tol, "{}: C qd != ID(q, qd, 0) - G at joint {i}: {err:e} > {tol:e}", A::NAME);
        }
        let c = A::coriolis_matrix(&q, &qd);
        let tol = ROUND * N as f64 * max_abs(&c) * norm_inf(&qd);
        let from_matrix = mat_vec(&c, &qd);
        for i in 0..N {
            let err = (from_matrix[i] - cqd[i]).abs();
            assert!(err <= tol, "{}: C(q, qd) qd != coriolis_vector at joint {i}: {err:e} > {tol:e}", A::NAME);
        }
    }
}

/// forward_dynamics(q, q̇, inverse_dynamics(q, q̇, q̈)) = q̈, nominal and perturbed.
pub fn forward_inverse_identity<A: Arm<N>, const N: usize>(salt: u64) {
    let mut rng = rng_for::<A, N>(salt);
    for _ in 0..STATES {
        let (q, qd) = random_state::<N>(&mut rng);
        let qdd: [f64; N] = rng.vector(-10.0, 10.0);
        let p = perturbed(&mut rng, &A::NOMINAL);
        for (params, what) in [(A::NOMINAL, "nominal"), (p, "perturbed")] {
            let tau = A::inverse_dynamics_param(&q, &qd, &qdd, &params);
            let back = A::forward_dynamics_param(&q, &qd, &tau, &params);
            let m = A::mass_matrix_param(&q, &params);
            let cancel = norm_inf(&A::coriolis_vector_param(&q, &qd, &params))
                + norm_inf(&A::gravity_param(&q, &params))
                + norm_inf(&tau);
            let tol = ROUND * condition::<A, N>(&q, &params) * (1.0 + cancel / norm_inf(&mat_vec(&m, &qdd)));
            let err = rel_err(&back, &qdd);
            assert!(err <= tol, "{}: {what} FD(ID(qdd)) = {back:?} != {qdd:?}: {err:e} > {tol:e}", A::NAME);
        }
    }
}

/// G = ∂V/∂q by central differences.
pub fn gravity_is_potential_gradient<A: Arm<N>, const N: usize>(salt: u64) {
    let mut rng = rng_for::<A, N>(salt);
    let h = f64::EPSILON.cbrt();
    let eps23 = f64::EPSILON.powf(2.0 / 3.0);
    // One coordinate moves up to N link angles (relative angles) at unit rate each.
    let omega = if A::RELATIVE_ANGLES { N as f64 } else { 1.0 };
    for _ in 0..STATES {
        let (q, _) = random_state::<N>(&mut rng);
        let p = perturbed(&mut rng, &A::NOMINAL);
        let g = A::gravity_param(&q, &p);
        let tol = 100.0 * eps23 * omega * torque_scale::<A, N>(&p);
        for i in 0..N {
            let (mut a, mut b) = (q, q);
            a[i] += h / omega;
            b[i] -= h / omega;
            let fd = (A::potential_energy_param(&a, &p) - A::potential_energy_param(&b, &p)) / (2.0 * h / omega);
            let err = (g[i] - fd).abs();
            assert!(err <= tol, "{}: G[{i}] = {} != dV/dq = {fd} at {q:?}: {err:e} > {tol:e}", A::NAME, g[i]);
        }
    }
}

/// T = ½ q̇ᵀ M q̇, tying the energy functions to M.
pub fn kinetic_energy_is_quadratic_form<A: Arm<N>, const N: usize>(salt: u64) {
    let mut rng = rng_for::<A, N>(salt);
    for _ in 0..STATES {
        let (q, qd) = random_state::<N>(&mut rng);
        let m = A::mass_matrix(&q);
        let mq = mat_vec(&m, &qd);
        let t: f64 = 0.5 * (0..N).map(|i| qd[i] * mq[i]).sum::<f64>();
        let got = A::kinetic_energy(&q, &qd);
        let tol = ROUND * (N * N) as f64 * max_abs(&m) * norm_inf(&qd).powi(2);
        assert!((got - t).abs() <= tol, "{}: T = {got} but ½ qdᵀ M qd = {t}", A::NAME);
    }
}

/// Total energy T + V of a plant with parameters `p`.
#[must_use]
pub fn energy<A: Arm<N>, const N: usize>(q: &[f64; N], qd: &[f64; N], p: &A::Params) -> f64 {
    A::kinetic_energy_param(q, qd, p) + A::potential_energy_param(q, p)
}

/// The gravity-driven natural rate √ρ(M⁻¹ ∂G/∂q) [rad/s] at configuration q.
fn gravity_rate<A: Arm<N>, const N: usize>(q: &[f64; N], p: &A::Params) -> f64 {
    let stiffness = |x: &[f64; N]| -> [f64; N] {
        let d = 1e-6;
        let a = A::gravity_param(&core::array::from_fn(|i| q[i] + d * x[i]), p);
        let b = A::gravity_param(&core::array::from_fn(|i| q[i] - d * x[i]), p);
        let kx: [f64; N] = core::array::from_fn(|i| (a[i] - b[i]) / (2.0 * d));
        m_inv::<A, N>(q, p, &kx)
    };
    spectral_radius(core::array::from_fn(|i| 1.0 - 0.1 * i as f64), stiffness).sqrt()
}

/// A torque-free RK4 run of `steps` steps of size h: the worst |E(t) − E(0)| / scale, and the
/// fastest rate [rad/s] seen along it (link angles turning, or gravity's natural rate).
fn energy_run<A: Arm<N>, const N: usize>(start: State<N>, p: &A::Params, h: f64, steps: usize) -> (f64, f64) {
    let mut s = start;
    let e0 = energy::<A, N>(&s.q, &s.qd, p);
    // Scale: the kinetic energy plus the potential energy's range over the arm's reach.
    let scale = A::kinetic_energy_param(&s.q, &s.qd, p) + torque_scale::<A, N>(p);
    let mut worst: f64 = 0.0;
    let mut rate = gravity_rate::<A, N>(&s.q, p).max(angle_rate::<A, N>(&s.qd));
    let every = (steps / 16).max(1);
    for k in 1..=steps {
        s = rk4_step::<A, N>(&s, &[0.0; N], p, h);
        worst = worst.max((energy::<A, N>(&s.q, &s.qd, p) - e0).abs() / scale);
        rate = rate.max(angle_rate::<A, N>(&s.qd));
        if k % every == 0 {
            rate = rate.max(gravity_rate::<A, N>(&s.q, p));
        }
    }
    (worst, rate)
}

/// Duration of the energy runs [s].
pub const ENERGY_T: f64 = 2.0;
/// ω h of the coarse energy run; the fine run halves h.
pub const ENERGY_OMEGA_H: f64 = 0.05;

/// Total energy is conserved without torque and friction: the drift shrinks like RK4's h⁴ when
/// the step is halved (a non-conservative model's would not), and stays below RK4's global
/// error bound (ω h)⁴ ω T plus the rounding of the steps taken.
pub fn energy_conserved<A: Arm<N>, const N: usize>(salt: u64) {
    let mut rng = rng_for::<A, N>(salt);
    for _ in 0..3 {
        let (q, qd) = random_state::<N>(&mut rng);
        let start = State { q, qd: core::array::from_fn(|i| 0.3 * qd[i]) };
        let p = perturbed(&mut rng, &A::NOMINAL);
        // A pilot run finds the fastest rate ω along the motion; the step follows from it.
        let mut omega = gravity_rate::<A, N>(&q, &p).max(angle_rate::<A, N>(&start.qd)).max(1.0);
        for _ in 0..3 {
            let h = ENERGY_OMEGA_H / omega;
            let (_, seen) = energy_run::<A, N>(start, &p, h, (ENERGY_T / h).ceil() as usize);
            if seen <= omega {
                break;
            }
            omega = seen;
        }
        let h = ENERGY_OMEGA_H / omega;
        let steps = (ENERGY_T / h).ceil() as usize;
        let (coarse, _) = energy_run::<A, N>(start, &p, h, steps);
        let (fine, _) = energy_run::<A, N>(start, &p, h / 2.0, 2 * steps);
        let rounding = ROUND * (2 * steps) as f64;
        let bound = (ENERGY_OMEGA_H / 2.0).powi(4) * omega * ENERGY_T + rounding;
        assert!(fine <= bound, "{}: energy drift {fine:e} > {bound:e} (ω = {omega:.3} rad/s)", A::NAME);
        assert!(
            fine <= rounding || coarse / fine > 8.0,
            "{}: drift does not converge like h^4: {coarse:e} at h = {h:e} s, {fine:e} at h/2",
            A::NAME
        );
    }
}
