//! Physical properties of the generated dynamics, at seeded random states, for every arm and
//! for perturbed plants (the parametric functions). These are independent of CasADi: a sign
//! error in the derivation breaks at least one of them.

mod common;

use common::{energy, is_positive_definite, mat_vec, norm_inf, rel_err, Rng};
use hinfgen::integrate::{rk4_step, State};
use hinfgen::{Arm, Params};

const STATES: usize = 200;

fn frob<const N: usize>(m: &[[f64; N]; N]) -> f64 {
    m.iter().flatten().map(|x| x * x).sum::<f64>().sqrt()
}

fn random_state<const N: usize>(rng: &mut Rng) -> ([f64; N], [f64; N]) {
    (rng.vector(-std::f64::consts::PI, std::f64::consts::PI), rng.vector(-3.0, 3.0))
}

/// M(q) = M(q)ᵀ ≻ 0.
fn mass_matrix_spd<A: Arm<N>, const N: usize>(rng: &mut Rng) {
    for _ in 0..STATES {
        let (q, _) = random_state::<N>(rng);
        let p = rng.params(&A::NOMINAL);
        for m in [A::mass_matrix(&q), A::mass_matrix_param(&q, &p)] {
            for i in 0..N {
                for j in 0..N {
                    assert!((m[i][j] - m[j][i]).abs() <= 1e-14 * frob(&m), "{}: M not symmetric at {q:?}", A::NAME);
                }
            }
            assert!(is_positive_definite(&m), "{}: M not positive definite at {q:?}: {m:?}", A::NAME);
        }
    }
}

/// N = Ṁ − 2C is skew-symmetric; Ṁ by central differences along q̇.
fn mdot_minus_2c_skew<A: Arm<N>, const N: usize>(rng: &mut Rng) {
    let h = 1e-5;
    for _ in 0..STATES {
        let (q, qd) = random_state::<N>(rng);
        let p = rng.params(&A::NOMINAL);
        let qp: [f64; N] = core::array::from_fn(|i| q[i] + h * qd[i]);
        let qm: [f64; N] = core::array::from_fn(|i| q[i] - h * qd[i]);
        let (mp, mm) = (A::mass_matrix_param(&qp, &p), A::mass_matrix_param(&qm, &p));
        let c = A::coriolis_matrix_param(&q, &qd, &p);
        let scale = frob(&A::mass_matrix_param(&q, &p)) * norm_inf(&qd);
        for i in 0..N {
            for j in 0..N {
                let nij = (mp[i][j] - mm[i][j]) / (2.0 * h) - 2.0 * c[i][j];
                let nji = (mp[j][i] - mm[j][i]) / (2.0 * h) - 2.0 * c[j][i];
                assert!(
                    (nij + nji).abs() <= 1e-7 * scale,
                    "{}: (Ṁ − 2C) not skew at q={q:?} qd={qd:?}: N[{i}][{j}] + N[{j}][{i}] = {:e}",
                    A::NAME,
                    nij + nji
                );
            }
        }
    }
}

/// C q̇ = ID(q, q̇, 0) − G, and C(q, q̇) q̇ agrees with coriolis_vector.
fn coriolis_consistency<A: Arm<N>, const N: usize>(rng: &mut Rng) {
    for _ in 0..STATES {
        let (q, qd) = random_state::<N>(rng);
        let id0 = A::inverse_dynamics(&q, &qd, &[0.0; N]);
        let g = A::gravity(&q);
        let lhs = A::coriolis_vector(&q, &qd);
        let rhs: Vec<f64> = (0..N).map(|i| id0[i] - g[i]).collect();
        let scale = norm_inf(&lhs).max(norm_inf(&g));
        let err = norm_inf(&lhs.iter().zip(&rhs).map(|(a, b)| a - b).collect::<Vec<_>>());
        assert!(err <= 1e-12 * scale, "{}: C qd != ID(q, qd, 0) - G: {err:e}", A::NAME);
        let cqd = mat_vec(&A::coriolis_matrix(&q, &qd), &qd);
        assert!(rel_err(&cqd, &lhs) <= 1e-12, "{}: C(q, qd) qd != coriolis_vector", A::NAME);
    }
}

/// forward_dynamics(q, q̇, inverse_dynamics(q, q̇, q̈)) = q̈, nominal and perturbed.
fn forward_inverse_identity<A: Arm<N>, const N: usize>(rng: &mut Rng) {
    for _ in 0..STATES {
        let (q, qd) = random_state::<N>(rng);
        let qdd: [f64; N] = rng.vector(-10.0, 10.0);
        let back = A::forward_dynamics(&q, &qd, &A::inverse_dynamics(&q, &qd, &qdd));
        assert!(rel_err(&back, &qdd) <= 1e-9, "{}: FD(ID(qdd)) = {back:?} != {qdd:?}", A::NAME);
        let p = rng.params(&A::NOMINAL);
        let back = A::forward_dynamics_param(&q, &qd, &A::inverse_dynamics_param(&q, &qd, &qdd, &p), &p);
        assert!(rel_err(&back, &qdd) <= 1e-9, "{}: perturbed FD(ID(qdd)) = {back:?} != {qdd:?}", A::NAME);
    }
}

/// G = ∂V/∂q by central differences.
fn gravity_is_potential_gradient<A: Arm<N>, const N: usize>(rng: &mut Rng) {
    let h = 1e-6;
    for _ in 0..STATES {
        let (q, _) = random_state::<N>(rng);
        let p = rng.params(&A::NOMINAL);
        let g = A::gravity_param(&q, &p);
        let fd: Vec<f64> = (0..N)
            .map(|i| {
                let mut a = q;
                let mut b = q;
                a[i] += h;
                b[i] -= h;
                (A::potential_energy_param(&a, &p) - A::potential_energy_param(&b, &p)) / (2.0 * h)
            })
            .collect();
        let scale: f64 = (0..N).map(|i| p.mass[i]).sum::<f64>() * 9.81 * (0..N).map(|i| p.length[i]).sum::<f64>();
        let err = norm_inf(&g.iter().zip(&fd).map(|(a, b)| a - b).collect::<Vec<_>>());
        assert!(err <= 1e-7 * scale, "{}: G != dV/dq at {q:?}: {g:?} vs {fd:?}", A::NAME);
    }
}

/// T = ½ q̇ᵀ M q̇, tying the energy functions to M.
fn kinetic_energy_is_quadratic_form<A: Arm<N>, const N: usize>(rng: &mut Rng) {
    for _ in 0..STATES {
        let (q, qd) = random_state::<N>(rng);
        let mq = mat_vec(&A::mass_matrix(&q), &qd);
        let t: f64 = 0.5 * (0..N).map(|i| qd[i] * mq[i]).sum::<f64>();
        let got = A::kinetic_energy(&q, &qd);
        assert!((got - t).abs() <= 1e-12 * t.abs().max(1.0), "{}: T = {got} but ½ qdᵀ M qd = {t}", A::NAME);
    }
}

/// Relative energy drift allowed over a torque-free, frictionless RK4 run at h = 0.25 ms for 2 s.
const ENERGY_RTOL: f64 = 1e-7;

/// Worst |E(t) − E(0)| / scale over a 2 s torque-free RK4 run with step h.
fn energy_drift<A: Arm<N>, const N: usize>(q: [f64; N], qd: [f64; N], p: &Params<N>, h: f64) -> f64 {
    let mut s = State { q, qd };
    let e0 = energy::<A, N>(&s.q, &s.qd, p);
    // Scale: the kinetic energy plus the potential energy's range over the arm's reach.
    let scale = A::kinetic_energy_param(&q, &qd, p)
        + (0..N).map(|i| p.mass[i]).sum::<f64>() * 9.81 * (0..N).map(|i| p.length[i]).sum::<f64>();
    let steps = (2.0 / h).round() as usize;
    let mut worst: f64 = 0.0;
    for _ in 0..steps {
        s = rk4_step::<A, N>(&s, &[0.0; N], p, h);
        worst = worst.max((energy::<A, N>(&s.q, &s.qd, p) - e0).abs() / scale);
    }
    worst
}

/// Total energy is conserved without torque and friction: the drift is below ENERGY_RTOL, and
/// it shrinks like RK4's h⁴ when the step is halved (a non-conservative model would not).
fn energy_conserved<A: Arm<N>, const N: usize>(rng: &mut Rng) {
    for _ in 0..3 {
        let (q, qd) = random_state::<N>(rng);
        let qd: [f64; N] = core::array::from_fn(|i| 0.3 * qd[i]);
        let p: Params<N> = rng.params(&A::NOMINAL);
        let coarse = energy_drift::<A, N>(q, qd, &p, 5e-4);
        let fine = energy_drift::<A, N>(q, qd, &p, 2.5e-4);
        assert!(fine <= ENERGY_RTOL, "{}: energy drift {fine:e} > {ENERGY_RTOL:e}", A::NAME);
        assert!(
            fine < 1e-12 || coarse / fine > 8.0,
            "{}: drift does not converge like h^4: {coarse:e} at h = 0.5 ms, {fine:e} at 0.25 ms",
            A::NAME
        );
    }
}

macro_rules! physics_tests {
    ($module:ident, $ty:ident, $n:literal) => {
        mod $module {
            use super::*;
            type A = hinfgen::arm::$ty;
            fn rng(salt: u64) -> Rng {
                Rng::new(0x5eed_0000 + salt + $n)
            }
            #[test]
            fn mass_matrix_is_spd() {
                mass_matrix_spd::<A, $n>(&mut rng(1));
            }
            #[test]
            fn mdot_minus_2c_is_skew() {
                mdot_minus_2c_skew::<A, $n>(&mut rng(2));
            }
            #[test]
            fn coriolis_vector_is_id_minus_gravity() {
                coriolis_consistency::<A, $n>(&mut rng(3));
            }
            #[test]
            fn forward_inverts_inverse_dynamics() {
                forward_inverse_identity::<A, $n>(&mut rng(4));
            }
            #[test]
            fn gravity_is_gradient_of_potential() {
                gravity_is_potential_gradient::<A, $n>(&mut rng(5));
            }
            #[test]
            fn kinetic_energy_matches_mass_matrix() {
                kinetic_energy_is_quadratic_form::<A, $n>(&mut rng(6));
            }
            #[test]
            fn energy_is_conserved() {
                energy_conserved::<A, $n>(&mut rng(7));
            }
        }
    };
}

hinfgen_generated::for_each_arm!(physics_tests);
