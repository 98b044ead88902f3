//! A payload attached to the UR5's last link: the dynamics are linear in each link's inertial
//! parameters (m, m c, I about the joint origin), so the arm with its payload must equal the arm
//! plus the payload alone (every other link massless) for every function linear in them:
//! inverse dynamics, M, G, the energies.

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
