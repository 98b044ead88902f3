//! The generated functions against CasADi's own evaluations (design/ir/<arm>.reference.json),
//! at 100 seeded random states per arm, for every function of every arm.

mod common;

use common::{arr, col_major, rel_err, Evaluations};
use hinfgen::{Arm, Params};

/// Normwise relative error allowed between generated Rust and CasADi: ‖rust − casadi‖∞ / ‖casadi‖∞.
const RTOL: f64 = 1e-12;

fn params<const N: usize>(e: &Evaluations, k: usize) -> Params<N> {
    let get = |name: &str| arr::<N>(&e.inputs[name][k]);
    Params { mass: get("mass"), length: get("length"), com: get("com"), inertia: get("inertia") }
}

fn check_arm<A: Arm<N>, const N: usize>() -> usize {
    let r = common::reference(A::NAME);
    assert_eq!(r.arm, A::NAME);
    assert!(r.samples >= 100, "{}: only {} samples", A::NAME, r.samples);
    let mut checked = 0;
    for (name, e) in &r.functions {
        let (out_name, want) = e.outputs.iter().next().expect("one output");
        for (k, want_k) in want.iter().enumerate().take(r.samples) {
            let v = |port: &str| arr::<N>(&e.inputs[port][k]);
            let got: Vec<f64> = match name.as_str() {
                "mass_matrix" => col_major(&A::mass_matrix(&v("q"))),
                "coriolis_matrix" => col_major(&A::coriolis_matrix(&v("q"), &v("qd"))),
                "coriolis_vector" => A::coriolis_vector(&v("q"), &v("qd")).to_vec(),
                "gravity" => A::gravity(&v("q")).to_vec(),
                "inverse_dynamics" => A::inverse_dynamics(&v("q"), &v("qd"), &v("qdd")).to_vec(),
                "forward_dynamics" => A::forward_dynamics(&v("q"), &v("qd"), &v("tau")).to_vec(),
                "kinetic_energy" => vec![A::kinetic_energy(&v("q"), &v("qd"))],
                "potential_energy" => vec![A::potential_energy(&v("q"))],
                "computed_torque" => {
                    A::computed_torque(&v("q"), &v("qd"), &v("q_ref"), &v("qd_ref"), &v("qdd_ref")).to_vec()
                }
                "hinf_auxiliary" => A::hinf_auxiliary(&v("q"), &v("e"), &v("ed")).to_vec(),
                "hinf_torque" => A::hinf_torque(&v("q"), &v("qd"), &v("q_ref"), &v("qd_ref"), &v("qdd_ref")).to_vec(),
                "mass_matrix_param" => col_major(&A::mass_matrix_param(&v("q"), &params(e, k))),
                "coriolis_matrix_param" => col_major(&A::coriolis_matrix_param(&v("q"), &v("qd"), &params(e, k))),
                "coriolis_vector_param" => A::coriolis_vector_param(&v("q"), &v("qd"), &params(e, k)).to_vec(),
                "gravity_param" => A::gravity_param(&v("q"), &params(e, k)).to_vec(),
                "inverse_dynamics_param" => {
                    A::inverse_dynamics_param(&v("q"), &v("qd"), &v("qdd"), &params(e, k)).to_vec()
                }
                "forward_dynamics_param" => {
                    A::forward_dynamics_param(&v("q"), &v("qd"), &v("tau"), &params(e, k)).to_vec()
                }
                "kinetic_energy_param" => vec![A::kinetic_energy_param(&v("q"), &v("qd"), &params(e, k))],
                "potential_energy_param" => vec![A::potential_energy_param(&v("q"), &params(e, k))],
                other => panic!("{}: reference has function {other} that this test does not know", A::NAME),
            };
            let err = rel_err(&got, want_k);
            assert!(
                err <= RTOL,
                "{}::{name} sample {k}: relative error {err:.3e} > {RTOL:e}\n  rust   {got:?}\n  casadi {:?} ({out_name})",
                A::NAME,
                want_k
            );
            checked += 1;
        }
    }
    assert_eq!(r.functions.len(), 19, "{}: expected all 19 functions in the reference", A::NAME);
    checked
}

macro_rules! cross_check {
    ($module:ident, $ty:ident, $n:literal) => {
        #[test]
        fn $module() {
            let checked = check_arm::<hinfgen::arm::$ty, $n>();
            assert!(checked >= 1900);
        }
    };
}

hinfgen_generated::for_each_arm!(cross_check);
