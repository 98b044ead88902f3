//! The frozen-configuration linearisation, for every arm: the blocks from the generated
//! closed-loop Jacobians against central differences of the law and the plant, nominal and
//! perturbed, and with saturated joints; on the nominal plant the closed loop's
//! error dynamics are exactly linear (computed torque: ë + K_v ė + K_p e = M⁻¹ (u − w)), so the
//! linearised loop about any reference state must be A = [[0, I], [−K_p − M⁻¹K_u,e, −K_v −
//! M⁻¹K_u,ė]] whatever the velocities and accelerations; and its H∞ norm from the torque
//! disturbance to z = [W x; √r u] must stay under the certified γ* at every configuration.

use hinfgen::analysis::{self, Linearised};
use hinfgen::law::Law;
use hinfgen::trajectory::Reference;
use hinfgen::{Arm, ControllerDesign, ParamSet};
use hinfgen_core::Rng;

/// Central differences of the law and the plant resolve the Jacobians to about 1e-9 of the
/// loop's scale (step 1e-5: truncation h² and round-off ε/h).
const DIFFERENCES: f64 = 1e-6;
/// The generated Jacobians against the exact error dynamics: round-off of the derivative graph
/// and of M⁻¹ K_u, relative to the loop's largest entry.
const GENERATED: f64 = 1e-9;

fn states<A: Arm<N>, const N: usize>(count: usize) -> Vec<Reference<N>> {
    let mut rng = Rng::new(23);
    (0..count)
        .map(|_| Reference {
            q: core::array::from_fn(|i| rng.uniform(A::Q_MIN[i].max(-3.0), A::Q_MAX[i].min(3.0))),
            qd: rng.vector::<N>(-1.0, 1.0),
            qdd: rng.vector::<N>(-2.0, 2.0),
        })
        .collect()
}

fn linearised<A: Arm<N>, const N: usize>(law: Law, d: &ControllerDesign<N>, r: &Reference<N>) -> Linearised {
    let effort = [f64::INFINITY; N];
    let blocks = analysis::blocks_generated::<A, N>(law, d, &A::NOMINAL, r, &effort).expect("the arm's own model");
    analysis::linearise::<A, N>(law, d, &r.q, &blocks)
}

fn generated_matches_differences<A: Arm<N>, const N: usize>() {
    let d = ControllerDesign::compiled::<A>();
    let mut rng = Rng::new(29);
    for (k, r) in states::<A, N>(10).iter().enumerate() {
        let plant = if k % 2 == 0 { A::NOMINAL } else { A::NOMINAL.scaled(&mut |_, _| rng.uniform(0.8, 1.2)) };
        // Every third state saturates the joints whose reference torque is largest.
        let effort: [f64; N] = if k % 3 == 2 {
            let tau = Law::ComputedTorque.command::<A, N>(&d, r, &r.q, &r.qd).tau;
            core::array::from_fn(|i| if tau[i].abs() > 1e-3 { 0.5 * tau[i].abs() } else { f64::INFINITY })
        } else {
            [f64::INFINITY; N]
        };
        for law in [Law::ComputedTorque, Law::Hinf { r: d.r() }] {
            let g = analysis::blocks_generated::<A, N>(law, &d, &plant, r, &effort).expect("the arm's own model");
            let c = analysis::blocks_by_differences::<A, N>(law, &d, &plant, r, &effort);
            assert_eq!(g.saturated, c.saturated);
            for (name, x, y) in [
                ("∂q̈/∂q", &g.a_q, &c.a_q),
                ("∂q̈/∂q̇", &g.a_qd, &c.a_qd),
                ("M_p⁻¹", &g.b, &c.b),
                ("∂τ/∂q", &g.k_q, &c.k_q),
                ("∂τ/∂q̇", &g.k_qd, &c.k_qd),
            ] {
                let scale = x.amax().max(y.amax()).max(1e-12);
                let err = (x - y).amax() / scale;
                assert!(
                    err <= DIFFERENCES,
                    "{} {} state {k}: {name} differs from central differences by {err:e} of its scale",
                    A::NAME,
                    law.label()
                );
            }
        }
    }
}

fn exact_error_dynamics<A: Arm<N>, const N: usize>() {
    let d = ControllerDesign::compiled::<A>();
    for (k, r) in states::<A, N>(20).iter().enumerate() {
        for law in [Law::ComputedTorque, Law::Hinf { r: d.r() }] {
            let l = linearised::<A, N>(law, &d, r);
            let a = l.plant.closed();
            let m = A::mass_matrix(&r.q);
            let minv = hinfgen_sim::DMatrix::from_fn(N, N, |i, j| m[i][j]).try_inverse().expect("M is invertible");
            let mku = &minv * &l.ku;
            let scale = a.amax().max(1.0);
            for i in 0..N {
                for j in 0..2 * N {
                    let expected =
                        if j < N { -d.gains.kp[i][j] - mku[(i, j)] } else { -d.gains.kv[i][j - N] - mku[(i, j)] };
                    let got = a[(N + i, j)];
                    assert!(
                        (got - expected).abs() <= GENERATED * scale,
                        "{} {} state {k}: A[{}, {j}] = {got}, the exact error dynamics give {expected}",
                        A::NAME,
                        law.label(),
                        N + i
                    );
                }
            }
        }
    }
}

fn norm_within_gamma_star<A: Arm<N>, const N: usize>() {
    let d = ControllerDesign::compiled::<A>();
    for (k, r) in states::<A, N>(12).iter().enumerate() {
        for law in [Law::ComputedTorque, Law::Hinf { r: d.r() }] {
            let gamma = law.certified_gamma(&d);
            let (norm, _) = linearised::<A, N>(law, &d, r).to_performance().hinf_norm().expect("the loop is stable");
            assert!(
                norm <= gamma * (1.0 + GENERATED),
                "{} {} state {k}: the frozen loop's H∞ norm {norm} exceeds γ* = {gamma}",
                A::NAME,
                law.label()
            );
        }
    }
}

macro_rules! frozen_tests {
    ($module:ident, $ty:ident, $n:literal) => {
        mod $module {
            #[test]
            fn exact_error_dynamics() {
                super::exact_error_dynamics::<hinfgen::arm::$ty, $n>();
            }
            #[test]
            fn generated_matches_differences() {
                super::generated_matches_differences::<hinfgen::arm::$ty, $n>();
            }
            #[test]
            fn norm_within_gamma_star() {
                super::norm_within_gamma_star::<hinfgen::arm::$ty, $n>();
            }
        }
    };
}

hinfgen_generated::for_each_arm!(frozen_tests);

/// The comparison can fail: a controller whose K_p is 10 % off its design breaks the exact
/// error dynamics by far more than the tolerance.
#[test]
fn a_wrong_gain_is_caught() {
    type Paper = hinfgen::arm::Paper2link;
    let d = ControllerDesign::compiled::<Paper>();
    let r = &states::<Paper, 2>(1)[0];
    let mut off = d.clone();
    off.gains.kp[0][0] *= 1.1;
    let a = linearised::<Paper, 2>(Law::ComputedTorque, &off, r).plant.closed();
    assert!((a[(2, 0)] + d.gains.kp[0][0]).abs() > 0.05 * d.gains.kp[0][0]);
}
