//! The study runner's single-precision controllers: the arm crate's generated `single` laws
//! against the f64 plant, and design/studies/ur5_f32.toml, which sets them beside their f64
//! twins.

use std::path::Path;

use hinfgen::arm::Ur5;
use hinfgen::law::{Law, Precision};
use hinfgen::study::{self, PrecisionKind, RunResult, Study};
use hinfgen::trajectory::Reference;
use hinfgen::{Arm, ControllerDesign};
use hinfgen_generated::ur5::single;
use nalgebra::{DMatrix, DVector};

fn f32s(v: &[f64; 6]) -> [f32; 6] {
    v.map(|x| x as f32)
}

fn f32m(m: &[[f64; 6]; 6]) -> [[f32; 6]; 6] {
    m.map(|row| row.map(|x| x as f32))
}

#[test]
fn the_f32_controllers_torque_is_the_single_modules_law_bit_for_bit() {
    let d = ControllerDesign::<6>::compiled::<Ur5>();
    let g = &d.gains;
    let q = [0.31, -1.22, 1.13, -1.41, -1.29, 0.21];
    let qd = [0.4, -0.3, 0.25, 0.6, -0.5, 0.35];
    let r = Reference { q: [0.3, -1.2, 1.1, -1.4, -1.3, 0.2], qd: [0.5, -0.2, 0.3, 0.5, -0.4, 0.3], qdd: [1.0; 6] };
    for law in [Law::ComputedTorque, Law::Hinf { r: d.r() }, Law::Hinf { r: 3.0 * d.r() }] {
        let got = law.command_in::<Ur5, 6>(Precision::F32, &d, &r, &q, &qd);
        let (sq, sqd, sr, srd, srdd) = (f32s(&q), f32s(&qd), f32s(&r.q), f32s(&r.qd), f32s(&r.qdd));
        let (kp, kv, p21, p22) = (f32m(&g.kp), f32m(&g.kv), f32m(&g.p21), f32m(&g.p22));
        let want = match law {
            Law::ComputedTorque => single::computed_torque(&sq, &sqd, &sr, &srd, &srdd, &kp, &kv, &p21, &p22, 0.0),
            Law::Hinf { r: w } => single::hinf_torque(&sq, &sqd, &sr, &srd, &srdd, &kp, &kv, &p21, &p22, w as f32),
        };
        for (j, (got, want)) in got.tau.iter().zip(want).enumerate() {
            assert_eq!(got.to_bits(), f64::from(want).to_bits(), "{law:?} joint {j}");
        }
        // It is not the f64 law, and it is near it (docs/f32-error.md: at most 4e-5 of 1 + |τ|).
        let f64_tau = law.command_in::<Ur5, 6>(Precision::F64, &d, &r, &q, &qd).tau;
        let got = law.command_in::<Ur5, 6>(Precision::F32, &d, &r, &q, &qd);
        let scale = 1.0 + f64_tau.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        let apart = got.tau.iter().zip(&f64_tau).fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
        assert!(apart > 0.0 && apart <= 4e-5 * scale, "{law:?}: {apart:e} of {scale}");
    }
}

fn ur5_f32_study() -> (Study<6>, Vec<RunResult<6>>) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/design/studies/ur5_f32.toml");
    let file = study::load(Path::new(path)).expect("study file");
    let s = Study::<6>::new(file, "design/studies/ur5_f32.toml").expect("valid study");
    let runs = s.run::<Ur5>(|_| {}).expect("runs");
    (s, runs)
}

/// The f32 loop differs from the f64 loop by the torque difference δ = τ_f32 − τ_f64 its law
/// adds at each control sample. With the controller's exact model, the tracking error obeys
/// ë + K_v ė + K_p e = −M(q)⁻¹ (δ + …), and the H∞ law adds (1/r) M⁻² (P₂₁ e + P₂₂ ė) to the
/// stiffness and damping. The UR5's K_p = 100 I, K_v = 20 I are critically damped, and the H∞
/// term adds more damping than stiffness (P₂₂ ≈ 5 P₂₁), so the error response to an
/// acceleration is never negative and its gain is at most 1/λ_min(K_p): the runs' positions can
/// be no further apart than sup ‖M⁻¹ δ‖∞ / λ_min(K_p). The factor 2 covers the zero-order hold
/// (2 ms, against the 0.1 s time constant of the error) and the coupling of the joints through M.
///
/// That argument needs dynamics Lipschitz in the state. Coulomb friction is not: sgn(q̇) flips
/// at a velocity reversal a step earlier in one run than in the other, a torque difference of
/// 2 F_c for that step, which no bound on δ covers. There the test asks only that f32 moves the
/// positions by less than 10⁻⁴ of the f64 run's own largest tracking error.
#[test]
fn the_f32_and_f64_loops_differ_within_the_derived_bound() {
    let (s, runs) = ur5_f32_study();
    let d = ControllerDesign::<6>::compiled::<Ur5>();
    let kp_min = {
        let kp = DMatrix::from_fn(6, 6, |i, j| d.gains.kp[i][j]);
        kp.symmetric_eigenvalues().min()
    };
    let every = (s.file.control_period.expect("sampled") / s.file.step).round() as usize;
    let mut failures = Vec::new();
    let mut compared = 0;
    for r in runs.iter().filter(|r| r.controller.precision == PrecisionKind::F32) {
        let twin = runs
            .iter()
            .find(|t| {
                t.controller.precision == PrecisionKind::F64
                    && t.case.name == r.case.name
                    && t.controller.same_law_as(&r.controller)
            })
            .expect("an f64 twin");
        let law = s.law::<Ur5>(&r.controller);
        // sup ‖M⁻¹ δ‖∞ over the f32 run's control samples, δ evaluated at its states.
        let mut drive = 0.0_f64;
        for x in r.run.samples.iter().step_by(every) {
            let reference = s.trajectory.at(x.t);
            let tau32 = law.command_in::<Ur5, 6>(Precision::F32, &d, &reference, &x.q, &x.qd).tau;
            let tau64 = law.command_in::<Ur5, 6>(Precision::F64, &d, &reference, &x.q, &x.qd).tau;
            let m = Ur5::mass_matrix(&x.q);
            let m = DMatrix::from_fn(6, 6, |i, j| m[i][j]);
            let delta = DVector::from_fn(6, |i, _| tau32[i] - tau64[i]);
            let a = m.lu().solve(&delta).expect("M is invertible");
            drive = drive.max(a.amax());
        }
        let max_e = twin.run.metrics.max_e.iter().copied().fold(0.0_f64, f64::max);
        let (bound, how) = match r.case.friction {
            hinfgen::study::FrictionModel::None => (2.0 * drive / kp_min, "2 sup|M^-1 delta| / min eig K_p"),
            _ => (1e-4 * max_e, "1e-4 max |e| of the f64 run"),
        };
        let apart = r
            .run
            .samples
            .iter()
            .zip(&twin.run.samples)
            .map(|(a, b)| a.q.iter().zip(&b.q).fold(0.0_f64, |m, (x, y)| m.max((x - y).abs())))
            .fold(0.0_f64, f64::max);
        let name = format!("{}/{}", r.controller.name, r.case.name);
        println!(
            "{name}: max |q_f32 - q_f64| = {apart:.3e} rad, bound {bound:.3e} rad ({how}), max |e| {max_e:.3e} rad"
        );
        if !(apart > 0.0 && apart <= bound) {
            failures.push(format!("{name}: {apart:e} not in (0, {bound:e}]"));
        }
        compared += 1;
    }
    assert_eq!(compared, 6, "two f32 controllers on three cases");
    assert!(failures.is_empty(), "{failures:?}");
}

#[test]
fn a_payload_runs_in_f64_only() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/design/studies/ur5_f32.toml");
    let text = std::fs::read_to_string(path).expect("study file").replacen(
        "precision = \"f32\"",
        "precision = \"f32\"\npayload = { mass = 1.0, com = [0.0, 0.0, 0.05] }",
        1,
    );
    let file: hinfgen::study::StudyFile = toml::from_str(&text).expect("parses");
    let err = Study::<6>::new(file, "ur5_f32.toml").err().expect("refused").to_string();
    assert!(err.starts_with("ur5_f32.toml: controllers[1].precision: \"f32\" runs the arm's generated"), "{err}");
    assert!(!err.contains('\n'), "{err}");
}
