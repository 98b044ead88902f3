//! A payload attached to the UR5's last link: the dynamics are linear in each link's inertial
//! parameters (m, m c, I about the joint origin), so the arm with its payload must equal the arm
//! plus the payload alone (every other link massless) for every function linear in them:
//! inverse dynamics, M, G, the energies. And a payload the controller knows: its laws on the
//! model with the payload are the generated laws when the payload weighs nothing, and they track
//! a plant that carries it exactly.

use hinfgen::Arm;
use hinfgen::arm::Ur5;
use hinfgen::payload::{Payload, attach};
use hinfgen_core::Rng;
use hinfgen_core::vec::rel_err;

#[test]
fn payload_adds_its_own_dynamics() {
    let nominal = Ur5::NOMINAL;
    let payload = Payload { mass: 2.5, com: [0.01, -0.02, 0.08], inertia: [4e-3, 5e-3, 3e-3, 1e-4, -2e-4, 3e-4] };
    let with = attach(&nominal, &payload);
    // The payload alone: a last link that is only the payload, every other link massless.
    let mut alone = nominal;
    alone.mass = [0.0; 6];
    alone.com = [[0.0; 3]; 6];
    alone.inertia = [[0.0; 6]; 6];
    alone.mass[5] = payload.mass;
    alone.com[5] = payload.com;
    alone.inertia[5] = payload.inertia;
    let mut rng = Rng::new(5);
    for _ in 0..100 {
        let (q, qd, qdd): ([f64; 6], [f64; 6], [f64; 6]) =
            (rng.vector(-3.0, 3.0), rng.vector(-3.0, 3.0), rng.vector(-10.0, 10.0));
        let sum: [f64; 6] = core::array::from_fn(|i| {
            Ur5::inverse_dynamics_param(&q, &qd, &qdd, &nominal)[i]
                + Ur5::inverse_dynamics_param(&q, &qd, &qdd, &alone)[i]
        });
        let got = Ur5::inverse_dynamics_param(&q, &qd, &qdd, &with);
        assert!(rel_err(&got, &sum) <= 1e-13, "{got:?} vs {sum:?}");
        let t = Ur5::kinetic_energy_param(&q, &qd, &nominal) + Ur5::kinetic_energy_param(&q, &qd, &alone);
        assert!((Ur5::kinetic_energy_param(&q, &qd, &with) - t).abs() <= 1e-13 * t.abs().max(1.0));
        let v = Ur5::potential_energy_param(&q, &nominal) + Ur5::potential_energy_param(&q, &alone);
        assert!((Ur5::potential_energy_param(&q, &with) - v).abs() <= 1e-13 * v.abs().max(1.0));
    }
    // And it changes the arm: a 2.5 kg payload is felt at the shoulder.
    let q = [0.0, -1.0, 1.0, 0.0, 0.5, 0.0];
    assert!((Ur5::gravity_param(&q, &with)[1] - Ur5::gravity_param(&q, &nominal)[1]).abs() > 1.0);
}

/// The laws of a design with a known payload are computed from the `_param` functions; with a
/// massless payload they must be the generated laws (computed torque and the H∞ law at several
/// r), to round-off, at seeded states.
#[test]
fn a_known_massless_payload_gives_the_generated_laws() {
    use hinfgen::ControllerDesign;
    use hinfgen::law::Law;
    use hinfgen::trajectory::Reference;
    let base = ControllerDesign::<6>::compiled::<Ur5>();
    let mut with = base.clone();
    with.payload = Some(Payload { mass: 0.0, com: [0.0; 3], inertia: [0.0; 6] });
    let mut rng = Rng::new(11);
    for _ in 0..200 {
        let (q, qd): ([f64; 6], [f64; 6]) = (rng.vector(-3.0, 3.0), rng.vector(-2.0, 2.0));
        let r = Reference { q: rng.vector(-3.0, 3.0), qd: rng.vector(-2.0, 2.0), qdd: rng.vector(-5.0, 5.0) };
        for law in [Law::ComputedTorque, Law::Hinf { r: base.r() }, Law::Hinf { r: 1e-3 }] {
            let want = law.command::<Ur5, 6>(&base, &r, &q, &qd);
            let got = law.command::<Ur5, 6>(&with, &r, &q, &qd);
            assert!(rel_err(&got.tau, &want.tau) <= 1e-12, "{law:?}: {:?} vs {:?}", got.tau, want.tau);
            let scale = want.u.iter().fold(0.0_f64, |m, x| m.max(x.abs())).max(1e-300);
            let du = got.u.iter().zip(&want.u).fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
            assert!(
                du <= 1e-11 * scale.max(want.tau.iter().fold(0.0_f64, |m, x| m.max(x.abs())) * 1e-3),
                "{law:?}: u {du:e}"
            );
        }
    }
}

/// A controller that knows the plant's payload exactly tracks it with round-off error from zero
/// initial error and no disturbance (computed torque linearises the loop exactly); one that does
/// not know it does not.
#[test]
fn a_known_payload_tracks_the_plant_that_carries_it() {
    use hinfgen::study::Study;
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/design/studies/paper_robustness.toml"))
        .expect("the robustness study");
    let mut f: hinfgen::study::StudyFile = toml::from_str(&text).expect("valid study");
    f.uncertainty = None;
    f.notes = None;
    f.horizon = 0.5;
    f.trajectory.tf = 0.4;
    f.cases.retain(|c| c.name == "nominal");
    f.controllers.retain(|c| c.name == "ctc" || c.name == "ctc_payload");
    assert_eq!(f.controllers.len(), 2, "the shipped study has ctc and ctc_payload");
    let ir = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/design/ir"));
    let design = hinfgen::study::read_design::<hinfgen::arm::Paper2link, 2>(ir).expect("the paper arm's IR");
    let study = Study::<2>::new(f, "paper_robustness.toml").expect("valid study").with_design(design);
    let runs = study.run::<hinfgen::arm::Paper2link>(|_| {}).expect("runs");
    let max_e = |name: &str| {
        let r = runs.iter().find(|r| r.controller.name == name).expect("run");
        r.run.metrics.max_e.iter().fold(0.0_f64, |m, x| m.max(*x))
    };
    assert!(max_e("ctc_payload") < 1e-9, "the exact model tracks exactly: {:e}", max_e("ctc_payload"));
    assert!(max_e("ctc") > 1e-4, "the unknown payload is felt: {:e}", max_e("ctc"));
}
