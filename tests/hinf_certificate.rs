//! The H∞ certificate: the generated constants equal the design values in the IR, and for the
//! paper's arm the simulated closed loop satisfies ‖z‖₂ ≤ γ*‖w‖₂ with zero initial error.

use hinfgen::Arm;
use hinfgen::disturbance::{RandomSignal, Signal};
use hinfgen::friction::Friction;
use hinfgen::sim::{ControllerDesign, Integrator, Law, Scenario, simulate};
use hinfgen::trajectory::Trajectory;
use serde_json::Value;

fn certificate(arm: &str) -> Value {
    let path = format!("{}/design/ir/{arm}.json", env!("CARGO_MANIFEST_DIR"));
    let doc: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    doc["certificate"].clone()
}

fn constants_match<A: Arm<N>, const N: usize>() {
    let c = certificate(A::NAME);
    assert_eq!(A::BETA_STAR, c["beta_star"].as_f64().unwrap());
    assert_eq!(A::GAMMA_STAR, c["gamma_star"].as_f64().unwrap());
    assert_eq!(A::GAMMA_CTC_STAR, c["gamma_ctc_star"].as_f64().unwrap());
    assert_eq!(A::R, c["r"].as_f64().unwrap());
    let closed_form = (1.0 / A::R + 1.0 / A::BETA_STAR).powf(-0.5);
    assert!((A::GAMMA_STAR - closed_form).abs() <= 1e-14 * closed_form);
    assert!((A::gamma_star_at(A::R) - A::GAMMA_STAR).abs() <= 1e-14 * A::GAMMA_STAR);
    // The design the runtime reads from the IR is the one the crate was generated with.
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("design/ir");
    let read = hinfgen::study::read_design::<A, N>(&dir).expect("the shipped IR's design");
    let compiled = ControllerDesign::<N>::compiled::<A>();
    assert_eq!(read.gains, compiled.gains);
    assert_eq!(read.w, compiled.w);
    assert_eq!((read.beta_star, read.max_control_period), (compiled.beta_star, compiled.max_control_period));
    assert_eq!(read.gamma_star_at(A::R), A::GAMMA_STAR);
}

macro_rules! constants_test {
    ($module:ident, $ty:ident, $n:literal) => {
        #[test]
        fn $module() {
            constants_match::<hinfgen::arm::$ty, $n>();
        }
    };
}

mod constants {
    use super::*;
    hinfgen_generated::for_each_arm!(constants_test);
}

type Paper = hinfgen::arm::Paper2link;

fn paper_run(law: Law, w: Signal<2>) -> (f64, f64) {
    let deg = std::f64::consts::PI / 180.0;
    let s = Scenario {
        trajectory: Trajectory::Cubic { q0: [10.0 * deg, 15.0 * deg], qf: [75.0 * deg, 65.0 * deg], tf: 1.0 },
        law,
        design: ControllerDesign::compiled::<Paper>(),
        precision: hinfgen_sim::Precision::F64,
        friction: [Friction::None; 2],
        disturbances: vec![w],
        plant: Paper::NOMINAL,
        effort: Paper::EFFORT,
        initial_error: [0.0; 2],
        horizon: 2.0,
        integrator: Integrator::Rk4 { h: 1e-4 },
        sample_period: None,
        bound: 1e3,
        limits: hinfgen::sim::Limits::of::<Paper>(),
        hard_stops: None,
    };
    let run = simulate::<Paper, 2>(&s).expect("run");
    (run.metrics.z_l2, run.metrics.w_l2)
}

fn signals() -> Vec<(&'static str, Signal<2>)> {
    vec![
        ("constant T_d", Signal::Constant { value: [-10.0, 20.0] }),
        // Near the closed loop's bandwidth: the error dynamics have ω_n = √K_p = 10 rad/s.
        (
            "sinusoid 1.6 Hz",
            Signal::Sinusoid { amplitude: [15.0, -15.0], frequency: 10.0 / (2.0 * std::f64::consts::PI), phase: 0.3 },
        ),
        ("random", Signal::Random(RandomSignal::new(42, [10.0, 10.0], 5.0))),
    ]
}

#[test]
fn paper_arm_attenuation_is_within_the_certificate() {
    for r in [1.0, 1e-6] {
        let gamma = Paper::gamma_star_at(r);
        for (name, w) in signals() {
            let (z, wn) = paper_run(Law::Hinf { r }, w.clone());
            let ratio = z / wn;
            println!("r = {r:e}, {name}: ‖z‖/‖w‖ = {ratio:.4e}, γ* = {gamma:.4e}");
            assert!(wn > 1.0, "{name}: the disturbance must not vanish");
            assert!(ratio <= gamma, "r = {r}, {name}: ‖z‖/‖w‖ = {ratio:e} > γ* = {gamma:e}");
            assert!(ratio > 1e-3 * gamma, "{name}: ratio {ratio:e} implausibly small");
        }
    }
    for (name, w) in signals() {
        let (z, wn) = paper_run(Law::ComputedTorque, w);
        assert!(z / wn <= Paper::GAMMA_CTC_STAR, "CTC, {name}: {:e} > γ_ctc* = {:e}", z / wn, Paper::GAMMA_CTC_STAR);
    }
}

#[test]
fn paper_arm_constant_disturbance_matches_hinf_notes() {
    // docs/hinf.md: RK4, h = 1e-4 s, 2 s, T_d = [−10, 20] N m: ≈ 2.3e-4 (r = 1) and 8.6e-4 (r = 1e-6).
    let (z, w) = paper_run(Law::Hinf { r: 1.0 }, Signal::Constant { value: [-10.0, 20.0] });
    assert!((z / w - 2.3e-4).abs() < 0.05e-4, "r = 1: {:e}", z / w);
    let (z, w) = paper_run(Law::Hinf { r: 1e-6 }, Signal::Constant { value: [-10.0, 20.0] });
    assert!((z / w - 8.6e-4).abs() < 0.05e-4, "r = 1e-6: {:e}", z / w);
}
