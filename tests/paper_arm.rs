//! The paper's arm: the derived M and G equal eq. (12) (absolute angles from the upward
//! vertical, point masses at the tips), and the generated P solves the Lyapunov equation.

use hinfgen_core::Rng;
use hinfgen_generated::paper_2link as g;

#[test]
fn mass_matrix_and_gravity_equal_eq_12() {
    let (m1, m2, l1, l2, grav) = (10.0, 10.0, 4.0, 4.0, 9.81);
    let mut rng = Rng::new(12);
    for _ in 0..500 {
        let q: [f64; 2] = rng.vector(-7.0, 7.0);
        let (s1, c1, s2, c2) = (q[0].sin(), q[0].cos(), q[1].sin(), q[1].cos());
        let m12 = m2 * l1 * l2 * (s1 * s2 + c1 * c2);
        let want_m = [[(m1 + m2) * l1 * l1, m12], [m12, m2 * l2 * l2]];
        let want_g = [-(m1 + m2) * l1 * grav * s1, -m2 * l2 * grav * s2];
        let got_m = g::mass_matrix(&q);
        let got_g = g::gravity(&q);
        for i in 0..2 {
            assert!((got_g[i] - want_g[i]).abs() <= 1e-12 * 800.0, "G[{i}] at {q:?}: {got_g:?} vs {want_g:?}");
            for j in 0..2 {
                assert!((got_m[i][j] - want_m[i][j]).abs() <= 1e-12 * 320.0, "M at {q:?}: {got_m:?} vs {want_m:?}");
            }
        }
    }
}

#[test]
fn generated_p_solves_the_lyapunov_equation() {
    // A = [[0, I], [−K_p, −K_v]]; residual of P A + Aᵀ P + Q relative to ‖Q‖.
    let n = g::N;
    let mut a = [[0.0; 4]; 4];
    for i in 0..n {
        a[i][n + i] = 1.0;
        for j in 0..n {
            a[n + i][j] = -g::KP[i][j];
            a[n + i][n + j] = -g::KV[i][j];
        }
    }
    let (p, q) = (g::P, g::Q);
    let mut worst: f64 = 0.0;
    let qn = q.iter().flatten().map(|x| x * x).sum::<f64>().sqrt();
    for i in 0..4 {
        for j in 0..4 {
            let r: f64 = (0..4).map(|k| p[i][k] * a[k][j] + a[k][i] * p[k][j]).sum::<f64>() + q[i][j];
            worst = worst.max(r.abs() / qn);
        }
    }
    assert!(worst <= 1e-12, "Lyapunov residual {worst:e}");
    assert!(hinfgen_core::vec::is_positive_definite(&p), "P is not positive definite");
    // hinf.md's figures for this arm: diagonal blocks 262.5 I and 2.525 I, off-diagonal 0.5 I.
    assert!((p[0][0] - 262.5).abs() < 1e-9 && (p[2][2] - 2.525).abs() < 1e-12 && (p[0][2] - 0.5).abs() < 1e-12);
}

#[test]
fn hinf_torque_is_computed_torque_plus_auxiliary() {
    let mut rng = Rng::new(9);
    for _ in 0..100 {
        let (q, qd): ([f64; 2], [f64; 2]) = (rng.vector(-3.0, 3.0), rng.vector(-2.0, 2.0));
        let (qr, qdr, qddr): ([f64; 2], [f64; 2], [f64; 2]) =
            (rng.vector(-3.0, 3.0), rng.vector(-2.0, 2.0), rng.vector(-5.0, 5.0));
        let e = [qr[0] - q[0], qr[1] - q[1]];
        let ed = [qdr[0] - qd[0], qdr[1] - qd[1]];
        let d = g::DESIGN;
        let ctc = g::computed_torque(&q, &qd, &qr, &qdr, &qddr, &d.kp, &d.kv, &d.p21, &d.p22, d.r);
        let u = g::hinf_auxiliary(&q, &e, &ed, &d.kp, &d.kv, &d.p21, &d.p22, d.r);
        let hinf = g::hinf_torque(&q, &qd, &qr, &qdr, &qddr, &d.kp, &d.kv, &d.p21, &d.p22, d.r);
        // u = (1/r) M⁻¹ (P₂₁ e + P₂₂ ė): check M u r = P₂₁ e + P₂₂ ė.
        let m = g::mass_matrix(&q);
        for i in 0..2 {
            assert!((hinf[i] - (ctc[i] + u[i])).abs() <= 1e-12 * ctc[i].abs().max(1.0));
            let mu = g::R * (m[i][0] * u[0] + m[i][1] * u[1]);
            let rhs: f64 = (0..2).map(|j| g::P[2 + i][j] * e[j] + g::P[2 + i][2 + j] * ed[j]).sum();
            assert!((mu - rhs).abs() <= 1e-10 * rhs.abs().max(1.0), "M u r = {mu} but P2 x = {rhs}");
        }
    }
}

/// The laws take the design at run time: with gains other than the designed ones, computed torque
/// is M(q)(q̈_ref + K_v ė + K_p e) + C(q, q̇) q̇ + G(q) and u = (1/r) M⁻¹ (P₂₁ e + P₂₂ ė) for those
/// gains, evaluated through the generated dynamics.
#[test]
fn the_laws_follow_a_design_given_at_run_time() {
    let mut rng = Rng::new(17);
    for _ in 0..100 {
        let (q, qd): ([f64; 2], [f64; 2]) = (rng.vector(-3.0, 3.0), rng.vector(-2.0, 2.0));
        let (qr, qdr, qddr): ([f64; 2], [f64; 2], [f64; 2]) =
            (rng.vector(-3.0, 3.0), rng.vector(-2.0, 2.0), rng.vector(-5.0, 5.0));
        let (e, ed) = ([qr[0] - q[0], qr[1] - q[1]], [qdr[0] - qd[0], qdr[1] - qd[1]]);
        let off: [f64; 2] = rng.vector(-5.0, 5.0);
        let kp = [[400.0 + off[0], off[1]], [off[1], 300.0 - off[0]]];
        let kv = [[30.0, 1.0], [1.0, 25.0]];
        let (p21, p22): ([f64; 2], [f64; 2]) = (rng.vector(0.1, 2.0), rng.vector(0.1, 2.0));
        let (p21, p22) = ([[p21[0], 0.2], [0.1, p21[1]]], [[p22[0], 0.0], [0.3, p22[1]]]);
        let r = 0.37;
        let ctc = g::computed_torque(&q, &qd, &qr, &qdr, &qddr, &kp, &kv, &p21, &p22, r);
        let u = g::hinf_auxiliary(&q, &e, &ed, &kp, &kv, &p21, &p22, r);
        let commanded: [f64; 2] =
            core::array::from_fn(|i| qddr[i] + (0..2).map(|j| kv[i][j] * ed[j] + kp[i][j] * e[j]).sum::<f64>());
        let want = g::inverse_dynamics(&q, &qd, &commanded);
        let m = g::mass_matrix(&q);
        for i in 0..2 {
            assert!((ctc[i] - want[i]).abs() <= 1e-12 * want[i].abs().max(1.0), "{ctc:?} != {want:?}");
            let mu = r * (m[i][0] * u[0] + m[i][1] * u[1]);
            let rhs: f64 = (0..2).map(|j| p21[i][j] * e[j] + p22[i][j] * ed[j]).sum();
            assert!((mu - rhs).abs() <= 1e-10 * rhs.abs().max(1.0), "M u r = {mu} but P2 x = {rhs}");
        }
    }
}
