//! The fused closed-loop functions against the functions they fuse, for every arm: the law's
//! torque (computed torque, or computed torque plus the auxiliary input), saturated at ±effort,
//! into the plant's `forward_dynamics_param` with τ_ext added. The multi-output functions are not
//! in the arms' `FUNCTIONS` tables, so this is their cross-check; and the simulator's fused path
//! against the separate one on a sweep of the paper arm.

use std::path::Path;

use hinfgen::robustness::{Outcome, Uncertainty};
use hinfgen::sim::Evaluation;
use hinfgen::study::{self, Study};
use hinfgen::{Arm, ParamSet};
use hinfgen_core::Rng;

/// Relative agreement of two values, with an absolute floor at `scale`.
fn close(a: f64, b: f64, scale: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(scale)
}

fn fused_matches_separate<A: Arm<N>, const N: usize>() {
    let mut rng = Rng::new(19);
    let d = A::DESIGN;
    for k in 0..50 {
        let q: [f64; N] = core::array::from_fn(|i| {
            let (lo, hi) = (A::Q_MIN[i].max(-3.0), A::Q_MAX[i].min(3.0));
            rng.uniform(lo, hi)
        });
        let qd = rng.vector::<N>(-2.0, 2.0);
        let q_ref: [f64; N] = core::array::from_fn(|i| q[i] + rng.uniform(-0.2, 0.2));
        let qd_ref: [f64; N] = core::array::from_fn(|i| qd[i] + rng.uniform(-0.5, 0.5));
        let qdd_ref = rng.vector::<N>(-5.0, 5.0);
        let tau_ext = rng.vector::<N>(-5.0, 5.0);
        // Every other state saturates some joints.
        let effort: [f64; N] = core::array::from_fn(|i| if k % 2 == 0 { A::EFFORT[i] } else { rng.uniform(1.0, 50.0) });
        let p = A::NOMINAL.scaled(&mut |_, _| rng.uniform(0.8, 1.2));
        let ctc = A::computed_torque(&q, &qd, &q_ref, &qd_ref, &qdd_ref, &d);
        let e: [f64; N] = core::array::from_fn(|i| q_ref[i] - q[i]);
        let ed: [f64; N] = core::array::from_fn(|i| qd_ref[i] - qd[i]);
        let aux = A::hinf_auxiliary(&q, &e, &ed, &d);
        for (law, command, u) in
            [("computed_torque", ctc, [0.0; N]), ("hinf_torque", core::array::from_fn(|i| ctc[i] + aux[i]), aux)]
        {
            let tau: [f64; N] = core::array::from_fn(|i| command[i].clamp(-effort[i], effort[i]));
            let net: [f64; N] = core::array::from_fn(|i| tau[i] + tau_ext[i]);
            let qdd = A::forward_dynamics_param(&q, &qd, &net, &p);
            let (f_qdd, f_tau, f_u) = if law == "computed_torque" {
                A::closed_loop_computed_torque(&q, &qd, &q_ref, &qd_ref, &qdd_ref, &tau_ext, &effort, &d, &p)
            } else {
                A::closed_loop_hinf_torque(&q, &qd, &q_ref, &qd_ref, &qdd_ref, &tau_ext, &effort, &d, &p)
            };
            let t_scale = tau.iter().fold(1.0_f64, |a, b| a.max(b.abs()));
            let a_scale = qdd.iter().fold(1.0_f64, |a, b| a.max(b.abs()));
            for i in 0..N {
                assert!(
                    close(f_tau[i], tau[i], t_scale),
                    "{} {law} state {k}: tau[{i}] {} vs {}",
                    A::NAME,
                    f_tau[i],
                    tau[i]
                );
                assert!(close(f_u[i], u[i], t_scale), "{} {law} state {k}: u[{i}] {} vs {}", A::NAME, f_u[i], u[i]);
                assert!(
                    close(f_qdd[i], qdd[i], a_scale),
                    "{} {law} state {k}: qdd[{i}] {} vs {}",
                    A::NAME,
                    f_qdd[i],
                    qdd[i]
                );
            }
        }
    }
}

macro_rules! fused_test {
    ($module:ident, $ty:ident, $n:literal) => {
        #[test]
        fn $module() {
            fused_matches_separate::<hinfgen::arm::$ty, $n>();
        }
    };
}

mod fused {
    use super::*;
    hinfgen_generated::for_each_arm!(fused_test);
}

type Paper = hinfgen::arm::Paper2link;

/// The simulator's fused path gives the separate path's sweep metrics to round-off.
#[test]
fn fused_sweep_matches_separate_sweep() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/benches/sweep/paper_2link.toml");
    let mut f = study::load(Path::new(path)).unwrap();
    f.uncertainty.as_mut().unwrap().samples = 8;
    let s = Study::new(f, path).unwrap();
    let u = s.file.uncertainty.clone().unwrap();
    let plant = s.plant::<Paper>().unwrap();
    let run = |e: Evaluation| {
        let plan = Uncertainty::new::<Paper>(&s, &u).unwrap().with_evaluation(e);
        plan.run::<Paper>(&s, &plant, &|| {})
    };
    let (fused, separate) = (run(Evaluation::Fused), run(Evaluation::Separate));
    for (a, b) in fused.runs.iter().zip(&separate.runs) {
        for (x, y) in a.outcomes.iter().zip(&b.outcomes) {
            match (x, y) {
                (Outcome::Finished { max_e: m1, l2_e: l1, .. }, Outcome::Finished { max_e: m2, l2_e: l2, .. }) => {
                    for i in 0..2 {
                        assert!(
                            close(m1[i], m2[i], 1e-12) && close(l1[i], l2[i], 1e-12),
                            "{m1:?} {l1:?} vs {m2:?} {l2:?}"
                        );
                    }
                }
                _ => panic!("a run failed: {x:?} / {y:?}"),
            }
        }
    }
}
