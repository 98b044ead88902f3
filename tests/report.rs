//! The study report: a snapshot of a small study's report, no paper commentary in a non-paper
//! report, the notes file and its placeholders, and the computed claims (steady state against a
//! long simulation, the slowest pole, the frozen-configuration gain, the tick labels).

use hinfgen::sim::ControllerDesign;
use std::path::{Path, PathBuf};

use hinfgen::Arm;
use hinfgen::analysis;
use hinfgen::disturbance::Signal;
use hinfgen::friction::Friction;
use hinfgen::report;
use hinfgen::sim::{self, Integrator, Law, Scenario};
use hinfgen::study::{self, BatteryFile, Study, StudyFile};
use hinfgen::trajectory::Trajectory;
use nalgebra::{Complex, DMatrix};

type Paper = hinfgen::arm::Paper2link;
type Three = hinfgen::arm::Planar3link;

const PAPER_STUDY: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/design/studies/paper.toml");

fn paper_file() -> StudyFile {
    study::load(Path::new(PAPER_STUDY)).expect("the paper's study file")
}

fn out_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("hinfgen-report-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// The report of `study` (runs, then its battery if it has one), as written to report.md.
fn report_of<A: Arm<N>, const N: usize>(s: &Study<N>, name: &str) -> String {
    let runs = s.run::<A>(|_| {}).expect("runs");
    let battery = match &s.file.battery {
        Some(b) => study::run_battery::<A, N>(
            &s.design::<A>(),
            &s.trajectory,
            s.td,
            &b.r,
            s.file.horizon,
            s.file.step,
            Some(s),
        )
        .expect("battery"),
        None => Vec::new(),
    };
    let out = out_dir(name);
    report::write::<A, N>(s, &runs, &battery, &out).expect("report");
    let text = std::fs::read_to_string(out.join("report.md")).expect("report.md");
    std::fs::remove_dir_all(&out).unwrap();
    text
}

/// A small study of the paper arm without its notes or paper rows: a 0.5-s cubic, 1 s at 1 ms,
/// computed torque and H∞ at r = 1e-6, T_d alone and with Dahl friction, and the battery.
fn small_paper_study() -> Study<2> {
    let mut f = paper_file();
    f.notes = None;
    f.paper_table.clear();
    f.horizon = 1.0;
    f.step = 1e-3;
    f.trajectory.tf = 0.5;
    f.controllers.retain(|c| c.name != "hinf");
    f.cases.retain(|c| c.name == "td" || c.name == "td_dahl");
    f.battery = Some(BatteryFile { r: vec![1e-6] });
    Study::new(f, "small.toml").expect("valid")
}

/// The paper arm's report of a small study, whole: every section, every joint. Numbers print with
/// 4 significant digits; none of this study's values is at round-off level, so the text is
/// the same on every run.
#[test]
fn small_study_report_snapshot() {
    let text = report_of::<Paper, 2>(&small_paper_study(), "snapshot");
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path("snapshots");
    settings.set_prepend_module_to_snapshot(false);
    settings.bind(|| insta::assert_snapshot!("small_study_report", text));
}

/// A three-link study: every joint in every table and figure, and none of the paper's story.
#[test]
fn a_non_paper_report_holds_none_of_the_papers_numbers() {
    let mut f: StudyFile = toml::from_str(
        r#"
        arm = "planar_3link"
        horizon = 0.1
        step = 1e-5
        norm_sampling = 1e-4
        [trajectory]
        kind = "cubic"
        q0_deg = [10.0, 15.0, 5.0]
        qf_deg = [20.0, 25.0, 15.0]
        tf = 0.05
        [disturbance]
        td = [-1.0, 2.0, 0.5]
        [friction]
        sigma0 = [1.0, 1.2, 1.0]
        sigma1 = [1.0, 1.0, 1.0]
        sigma2 = [1.0, 1.0, 1.0]
        fc = [5.0, 1.0, 1.0]
        fs = [1.0, 1.0, 1.0]
        vs = [0.01, 0.01, 0.01]
        [[controllers]]
        name = "ctc"
        label = "computed torque"
        law = "ctc"
        [[controllers]]
        name = "hinf"
        label = "H∞ designed"
        law = "hinf"
        [[cases]]
        name = "td"
        label = "T_d"
        td = true
        friction = "none"
        [[cases]]
        name = "td_lugre"
        label = "T_d + LuGre"
        td = true
        friction = "lugre"
        "#,
    )
    .expect("a valid study");
    f.battery = None;
    let s = Study::<3>::new(f, "three.toml").expect("valid for planar_3link");
    let runs = s.run::<Three>(|_| {}).expect("runs");
    let out = out_dir("three");
    report::write::<Three, 3>(&s, &runs, &[], &out).expect("report");
    let full = std::fs::read_to_string(out.join("report.md")).unwrap();
    // The design section prints this arm's own P, whose first joint's entries equal the paper
    // arm's (the same K_p, K_v and Q there); every other section must hold none of its numbers.
    let start = full.find("## The design").expect("a design section");
    let end = start + full[start + 2..].find("\n## ").expect("a section after it") + 2;
    let text = format!("{}{}", &full[..start], &full[end..]);
    assert!(full[start..end].contains("planar_3link"), "{}", &full[start..end]);
    for phrase in
        ["320", "262.5", "2.525", "P₂₂/P₂₁", "paper", "0.147", "0.6367", "1e-6", "Case 1", "Case 2", "Table 1"]
    {
        assert!(!text.contains(phrase), "a planar_3link report contains {phrase:?}:\n{text}");
    }
    for head in ["max\\|e3\\| [rad]", "‖e3‖ L2", "peak \\|τ3\\|", "peak \\|u3\\|", "e3 steady [rad]", "peak \\|F3\\|"]
    {
        assert!(text.contains(head), "no column {head:?} in\n{text}");
    }
    let figures: Vec<String> = std::fs::read_dir(out.join("figures"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into())
        .collect();
    for stem in ["fig3_trajectory_q3", "torque_ctc", "torque_hinf", "friction_td_lugre"] {
        assert!(figures.contains(&format!("{stem}.svg")), "no {stem}.svg in {figures:?}");
        assert!(text.contains(&format!("(figures/{stem}.svg)")), "{stem} is not listed");
    }
    std::fs::remove_dir_all(&out).unwrap();
}

/// The shipped paper study renders its notes with every placeholder resolved (a coarser step
/// keeps the test fast; the notes' keys do not depend on it).
#[test]
fn the_paper_notes_resolve() {
    let mut f = paper_file();
    f.step = 1e-3;
    let s = Study::new(f, PAPER_STUDY).expect("valid");
    let text = report_of::<Paper, 2>(&s, "paper");
    assert!(text.contains("## Notes on this study ("), "no notes section");
    assert!(text.contains("paper.notes.md"), "the notes file is not named");
    assert!(!text.contains("{{") && !text.contains("}}"), "unresolved placeholder");
    assert!(text.contains("## Table 1 beside the paper's"));
}

#[test]
fn a_missing_notes_file_names_the_study_and_the_field() {
    let mut f = paper_file();
    f.notes = Some("missing.notes.md".into());
    let err = Study::<2>::new(f, "design/studies/paper.toml").err().expect("an error").to_string();
    assert!(
        err.starts_with("design/studies/paper.toml: notes: cannot read design/studies/missing.notes.md: "),
        "{err}"
    );
    assert_eq!(err.lines().count(), 1, "{err}");
}

/// An unknown placeholder fails the report before anything is written.
#[test]
fn an_unknown_placeholder_is_an_error_and_writes_nothing() {
    let dir = out_dir("notes");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("x.notes.md"), "fine: {{ctc.td.max_e1}}\nbad: {{ctc.td.max_e3}}\n").unwrap();
    let mut f = small_paper_study().file;
    f.notes = Some("x.notes.md".into());
    f.battery = None;
    let path = dir.join("x.toml").display().to_string();
    let s = Study::new(f, &path).expect("valid");
    let runs = s.run::<Paper>(|_| {}).unwrap();
    let out = dir.join("out");
    let err = report::write::<Paper, 2>(&s, &runs, &[], &out).unwrap_err();
    let notes = dir.join("x.notes.md").display().to_string();
    assert_eq!(
        err,
        format!(
            "{notes}: line 2: unknown placeholder `ctc.td.max_e3` in `{{{{ctc.td.max_e3}}}}` (keys are listed in the docs of runtime/report/src/lib.rs)"
        )
    );
    assert!(!out.exists(), "a failed report wrote {}", out.display());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn placeholders_give_values_and_ratios() {
    let values = [
        ("a".to_owned(), Some(3.0)),
        ("b".to_owned(), Some(1.5)),
        ("tiny".to_owned(), Some(1.25e-7)),
        ("not_run".to_owned(), None),
    ]
    .into_iter()
    .collect();
    let out = report::resolve_notes("x {{a}}, {{ a / b }}, {{tiny}}.", &values, "n.md").unwrap();
    assert_eq!(out, "x 3, 2, 1.25e-7.");
    // A key this run did not compute (the battery's under --no-battery) prints as a dash.
    let out = report::resolve_notes("{{not_run}} and {{a / not_run}}", &values, "n.md").unwrap();
    assert_eq!(out, "– and –");
    let err = report::resolve_notes("one\n{{a", &values, "n.md").unwrap_err();
    assert_eq!(err, "n.md: line 2: `{{` without a closing `}}`");
}

#[test]
fn numbers_and_tick_labels_are_clean() {
    assert_eq!(report::num(1.849e-3), "1.849e-3");
    assert_eq!(report::num(1e-6), "1e-6");
    assert_eq!(report::num(0.3461), "0.3461");
    assert_eq!(report::num(2.0), "2");
    assert_eq!(report::num(3761.2), "3761");
    // Round-off next to zero on an ordinary axis.
    assert_eq!(report::tick_label(4.337e-19, -1.0, 1.0), "0");
    assert_eq!(report::tick_label(1.2, 0.0, 2.0), "1.2");
    assert_eq!(report::tick_label(1.25, 0.0, 2.5), "1.25");
    assert_eq!(report::tick_label(-1500.0, -4000.0, 3000.0), "-1500");
    // Tiny and huge axes: scientific without padding zeros.
    assert_eq!(report::tick_label(1.5e-5, 0.0, 3e-5), "1.5e-5");
    assert_eq!(report::tick_label(2e-5, 0.0, 3e-5), "2e-5");
    assert_eq!(report::tick_label(2.5e6, 0.0, 5e6), "2.5e6");
}

/// The cubic of the paper's study, held at q_f after 1 s.
fn paper_cubic() -> (Trajectory<2>, [f64; 2]) {
    let deg = std::f64::consts::PI / 180.0;
    let qf = [75.0 * deg, 65.0 * deg];
    (Trajectory::Cubic { q0: [10.0 * deg, 15.0 * deg], qf, tf: 1.0 }, qf)
}

/// Time simulated for the steady state to settle: 14 time constants of the slowest pole at
/// r = 1e-6 (2.9 s).
const SETTLE: f64 = 40.0;
/// Relative agreement of the analytic steady error with the long simulation.
const STEADY_RTOL: f64 = 1e-5;

#[test]
fn steady_state_matches_a_long_simulation() {
    let (trajectory, q_f) = paper_cubic();
    let td = [-10.0, 20.0];
    for law in [Law::ComputedTorque, Law::Hinf { r: 1.0 }, Law::Hinf { r: 1e-6 }] {
        let ss =
            analysis::steady_state::<Paper, 2>(law, &ControllerDesign::compiled::<Paper>(), &Paper::NOMINAL, &q_f, &td)
                .expect("steady state");
        let s = Scenario {
            trajectory: trajectory.clone(),
            law,
            design: ControllerDesign::compiled::<Paper>(),
            precision: hinfgen_sim::Precision::F64,
            friction: [Friction::None; 2],
            disturbances: vec![Signal::Constant { value: td }],
            plant: Paper::NOMINAL,
            effort: Paper::EFFORT,
            initial_error: [0.0; 2],
            horizon: SETTLE,
            integrator: Integrator::Rk4 { h: 1e-3 },
            sample_period: None,
            bound: 1e3,
            limits: hinfgen::sim::Limits::of::<Paper>(),
            hard_stops: None,
        };
        let run = sim::simulate::<Paper, 2>(&s).expect("run");
        let end = run.samples.last().unwrap().e;
        for (j, (got, want)) in end.iter().zip(&ss.e).enumerate() {
            let rel = (got - want).abs() / want.abs();
            assert!(rel < STEADY_RTOL, "{law:?} joint {}: simulated {:e}, analytic {:e} ({rel:e})", j + 1, got, want);
        }
    }
}

/// The poles at q_f without disturbance, against A_cl = [[0, I], [−K_p − (1/r) M⁻²P₂₁, −K_v − (1/r) M⁻²P₂₂]]
/// from the paper arm's generated K_p, K_v and P; and the slowest pole at r = 1e-6 with T_d.
#[test]
fn the_poles_are_those_of_the_closed_loop() {
    use hinfgen_generated::paper_2link::{KP, KV, P};
    let (_, q_f) = paper_cubic();
    let r = 1e-6;
    let law = Law::Hinf { r };
    let ss = analysis::steady_state::<Paper, 2>(
        law,
        &ControllerDesign::compiled::<Paper>(),
        &Paper::NOMINAL,
        &q_f,
        &[0.0; 2],
    )
    .unwrap();
    assert!(ss.e.iter().all(|e| e.abs() < 1e-12), "{:?}", ss.e);
    let m = Paper::mass_matrix(&q_f);
    let minv = DMatrix::from_fn(2, 2, |i, j| m[i][j]).try_inverse().unwrap();
    let m2 = &minv * &minv;
    let p21 = DMatrix::from_fn(2, 2, |i, j| P[2 + i][j]);
    let p22 = DMatrix::from_fn(2, 2, |i, j| P[2 + i][2 + j]);
    let lower_e = -DMatrix::from_fn(2, 2, |i, j| KP[i][j]) - &m2 * &p21 / r;
    let lower_ed = -DMatrix::from_fn(2, 2, |i, j| KV[i][j]) - &m2 * &p22 / r;
    let a = DMatrix::from_fn(4, 4, |i, j| match (i < 2, j < 2) {
        (true, true) => 0.0,
        (true, false) => f64::from(u8::from(j - 2 == i)),
        (false, true) => lower_e[(i - 2, j)],
        (false, false) => lower_ed[(i - 2, j - 2)],
    });
    let mut want: Vec<Complex<f64>> = a.complex_eigenvalues().iter().copied().collect();
    want.sort_by(|x, y| y.re.total_cmp(&x.re));
    for (got, want) in ss.poles.iter().zip(&want) {
        assert!((got - want).norm() < 1e-6 * want.norm(), "pole {got} against {want}");
    }
    let with_td = analysis::steady_state::<Paper, 2>(
        law,
        &ControllerDesign::compiled::<Paper>(),
        &Paper::NOMINAL,
        &q_f,
        &[-10.0, 20.0],
    )
    .unwrap();
    let slow = with_td.slowest();
    assert!((slow.re + 0.3461).abs() < 1e-4 && slow.im == 0.0, "slowest pole {slow}");
}

/// The frozen-configuration gain is a worst case the certificate covers: at most γ* for every
/// law and arm, and within 0.2 % of it for the paper arm at r = 1e-6.
#[test]
fn the_frozen_gain_is_covered_by_gamma_star() {
    let at = hinfgen_generated::paper_2link::BETA_STAR_AT;
    for r in [1.0, 1e-2, 1e-4, 1e-6] {
        let g = analysis::frozen_gain::<Paper, 2>(Law::Hinf { r }, &ControllerDesign::compiled::<Paper>(), &at)
            .expect("stable");
        assert!(g <= Paper::gamma_star_at(r) * (1.0 + 1e-9), "r = {r:e}: {g:e} > γ* {:e}", Paper::gamma_star_at(r));
    }
    let g =
        analysis::frozen_gain::<Paper, 2>(Law::ComputedTorque, &ControllerDesign::compiled::<Paper>(), &at).unwrap();
    assert!(g <= Paper::GAMMA_CTC_STAR, "{g:e}");
    let tight = analysis::frozen_gain::<Paper, 2>(Law::Hinf { r: 1e-6 }, &ControllerDesign::compiled::<Paper>(), &at)
        .unwrap()
        / Paper::gamma_star_at(1e-6);
    assert!((0.998..1.0).contains(&tight), "{tight}");
    let at3 = hinfgen_generated::planar_3link::BETA_STAR_AT;
    for law in [Law::ComputedTorque, Law::Hinf { r: 1.0 }, Law::Hinf { r: 100.0 }] {
        let g = analysis::frozen_gain::<Three, 3>(law, &ControllerDesign::compiled::<Three>(), &at3).expect("stable");
        let gamma = match law {
            Law::ComputedTorque => Three::GAMMA_CTC_STAR,
            Law::Hinf { r } => Three::gamma_star_at(r),
        };
        assert!(g > 0.0 && g <= gamma * (1.0 + 1e-9), "{law:?}: {g:e} > {gamma:e}");
    }
}

/// ‖z‖² splits into ‖W x‖² + ‖√r u‖², and the auxiliary input's share grows as r shrinks.
#[test]
fn z_splits_into_its_parts() {
    let (trajectory, _) = paper_cubic();
    let share = |law: Law| {
        let s = Scenario {
            trajectory: trajectory.clone(),
            law,
            design: ControllerDesign::compiled::<Paper>(),
            precision: hinfgen_sim::Precision::F64,
            friction: [Friction::None; 2],
            disturbances: vec![Signal::Sinusoid { amplitude: [20.0, -20.0], frequency: 3.0, phase: 0.5 }],
            plant: Paper::NOMINAL,
            effort: Paper::EFFORT,
            initial_error: [0.0; 2],
            horizon: 2.0,
            integrator: Integrator::Rk4 { h: 1e-3 },
            sample_period: None,
            bound: 1e3,
            limits: hinfgen::sim::Limits::of::<Paper>(),
            hard_stops: None,
        };
        let m = sim::simulate::<Paper, 2>(&s).unwrap().metrics;
        let sum = m.z_x_l2.powi(2) + m.z_u_l2.powi(2);
        assert!((sum - m.z_l2.powi(2)).abs() <= 1e-12 * m.z_l2.powi(2), "{m:?}");
        (m.z_u_l2 / m.z_l2).powi(2)
    };
    assert_eq!(share(Law::ComputedTorque), 0.0);
    let (weak, strong) = (share(Law::Hinf { r: 1.0 }), share(Law::Hinf { r: 1e-6 }));
    assert!(weak < 0.01 && strong > 0.99, "{weak} {strong}");
}

/// The auxiliary-to-feedback ratio from the samples: u = (1/r) M⁻¹ P₂ x against M (K_p e + K_v ė).
#[test]
fn the_auxiliary_ratio_scales_with_one_over_r() {
    let s = small_paper_study();
    let runs = s.run::<Paper>(|_| {}).unwrap();
    let designed = runs.iter().find(|r| r.controller.name == "hinf_designed" && r.case.name == "td").unwrap();
    let ratio =
        analysis::auxiliary_ratio::<Paper, 2>(&s.design::<Paper>(), &designed.run.samples, &s.trajectory).unwrap();
    assert!(ratio > 1.0 && ratio < 100.0, "{ratio}");
    let ctc = runs.iter().find(|r| r.controller.name == "ctc" && r.case.name == "td").unwrap();
    assert_eq!(analysis::auxiliary_ratio::<Paper, 2>(&s.design::<Paper>(), &ctc.run.samples, &s.trajectory), Some(0.0));
}

/// On a run without disturbance on the exact model, u and the feedback M(K_p e + K_v ė) are both
/// round-off, relative to the arm's torques: their ratio is no number, and the report prints "–".
#[test]
fn a_round_off_auxiliary_ratio_prints_as_a_dash() {
    let mut f = small_paper_study().file;
    f.battery = None;
    // At the paper's step the exact-model run is exact to round-off (at 1 ms, RK4's own error
    // leaves a small but real e that u answers, and the ratio is a number).
    f.step = 1e-4;
    f.cases.retain(|c| c.name == "td");
    f.cases.push(study::CaseFile {
        name: "nominal".into(),
        label: "w = 0".into(),
        td: false,
        disturbance: vec![],
        friction: study::FrictionModel::None,
    });
    let s = Study::new(f, "small.toml").expect("valid");
    let runs = s.run::<Paper>(|_| {}).unwrap();
    let quiet = runs.iter().find(|r| r.controller.name == "hinf_designed" && r.case.name == "nominal").unwrap();
    assert!(quiet.run.samples.iter().any(|x| x.u != [0.0; 2]), "u is round-off, not exactly zero");
    assert_eq!(analysis::auxiliary_ratio::<Paper, 2>(&s.design::<Paper>(), &quiet.run.samples, &s.trajectory), None);
    let text = report_of::<Paper, 2>(&s, "roundoff");
    let row = text.lines().find(|l| l.starts_with("| H∞ (9), r = 1e-6 | w = 0 |")).expect("the w = 0 row");
    assert!(row.ends_with("| – | – |"), "{row}");
}

/// The setup paragraph lists the signals of the cases that have their own; a study without any
/// has no such paragraph.
#[test]
fn the_report_lists_each_cases_own_disturbances() {
    let mut f = small_paper_study().file;
    f.battery = None;
    f.cases.retain(|c| c.name == "td");
    let plain = report_of::<Paper, 2>(&Study::new(f.clone(), "small.toml").unwrap(), "plain-cases");
    assert!(!plain.contains("Cases with disturbance signals"), "{plain}");
    let signals = r#"
        disturbance = [
          { kind = "step", at = 0.5, value = [5.0, 0.0] },
          { kind = "sinusoid", amplitude = [1.0, 2.0], frequency = 1.6 },
          { kind = "noise", rms = [0.5, 0.5], cutoff = 5.0, seed = 3 },
        ]"#;
    let d: study::CaseFile =
        toml::from_str(&format!("name = \"bumps\"\nlabel = \"bumps\"\ntd = true\nfriction = \"none\"\n{signals}"))
            .unwrap();
    f.cases.push(d);
    let text = report_of::<Paper, 2>(&Study::new(f, "small.toml").unwrap(), "own-cases");
    assert!(
        text.contains(
            "Cases with disturbance signals of their own, summed [N·m per joint]: bumps (with T_d): step to (5, 0) at \
             0.5 s; sinusoid of amplitude (1, 2) at 1.6 Hz, phase 0 rad; noise of RMS (0.5, 0.5) below 5 Hz (seed 3)."
        ),
        "{text}"
    );
    assert!(text.contains("| computed torque (7) | bumps |"), "{text}");
}

/// A URDF arm's joints carry their names in the report's tables, its figures' titles and its CSV
/// headers; a planar arm's are numbered.
#[test]
fn a_urdf_arms_joints_are_named_in_tables_figures_and_csv() {
    type Ur5 = hinfgen::arm::Ur5;
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/design/studies/ur5.toml");
    let mut f = study::load(Path::new(path)).expect("the UR5 study");
    f.battery = None;
    f.controllers.retain(|c| c.name == "hinf");
    f.cases.retain(|c| c.name == "td_coulomb");
    let s = Study::<6>::new(f, path).expect("valid");
    let names = hinfgen::arm::joint_names::<hinfgen::arm::Ur5, 6>();
    assert_eq!(names[0], Some("shoulder_pan_joint"));
    assert_eq!(names[5], Some("wrist_3_joint"));
    let runs = s.run::<Ur5>(|_| {}).expect("runs");
    let out = out_dir("ur5-names");
    report::write::<Ur5, 6>(&s, &runs, &[], &out).expect("report");
    let text = std::fs::read_to_string(out.join("report.md")).unwrap();
    for want in [
        "max\\|e1\\| shoulder_pan_joint [rad]",
        "peak \\|τ6\\| wrist_3_joint [N m]",
        "e2 shoulder_lift_joint steady [rad]",
        "| 3 elbow_joint |",
        "| joint 4 (wrist_1_joint) |",
        "trajectory of joint 1 (shoulder_pan_joint), T_d + Coulomb",
        "tracking error of joint 6 (wrist_3_joint), H∞ (9)",
    ] {
        assert!(text.contains(want), "{want:?} missing from\n{text}");
    }
    let csv = std::fs::read_to_string(out.join("csv/hinf_td_coulomb.csv")).unwrap();
    let head = csv.lines().next().unwrap();
    for want in [
        "t [s]",
        "q_shoulder_pan_joint [rad]",
        "qd_wrist_3_joint [rad/s]",
        "tau_elbow_joint [N m]",
        "u_wrist_1_joint [N m]",
    ] {
        assert!(head.split(',').any(|c| c == want), "{want:?} missing from {head}");
    }
    std::fs::remove_dir_all(&out).unwrap();
    // The paper arm's joints are numbered: its tables keep their heads.
    assert_eq!(hinfgen::arm::joint_names::<Paper, 2>(), [None; 2]);
}

/// The extension point: an extra section's markdown, tables and figures land in the report,
/// after the certificate section.
#[test]
fn extra_sections_are_rendered_with_their_tables_and_figures() {
    let mut f = small_paper_study().file;
    f.battery = None;
    f.cases.retain(|c| c.name == "td");
    let s = Study::new(f, "small.toml").expect("valid");
    let runs = s.run::<Paper>(|_| {}).unwrap();
    let section = report::Section {
        title: "Robustness".into(),
        markdown: "Samples: 3.".into(),
        tables: vec![report::Table {
            head: vec!["controller".into(), "p50".into()],
            rows: vec![vec!["ctc".into(), "1e-3".into()]],
        }],
        values: vec![],
        figures: vec![report::Figure {
            stem: "robustness".into(),
            title: "Spread of max |e|".into(),
            columns: 1,
            panels: vec![report::Panel {
                title: "joint 1".into(),
                x: "sample".into(),
                y: "max |e1| [rad]".into(),
                series: vec![report::Series::line("ctc", vec![(0.0, 1e-3), (1.0, 2e-3), (2.0, 1.5e-3)])],
                references: vec![],
            }],
        }],
    };
    let out = out_dir("sections");
    report::write_with::<Paper, 2>(&s, &runs, &[], vec![section], &out).expect("report");
    let text = std::fs::read_to_string(out.join("report.md")).unwrap();
    let at = |needle: &str| text.find(needle).unwrap_or_else(|| panic!("no {needle:?} in\n{text}"));
    assert!(at("## The certificate against the simulation") < at("## Robustness"));
    assert!(at("## Robustness") < at("Samples: 3.") && at("Samples: 3.") < at("| controller | p50 |"));
    assert!(at("| ctc | 1e-3 |") < at("## Figures"));
    assert!(text.contains("- [robustness](figures/robustness.svg)"));
    assert!(out.join("figures/robustness.svg").exists() && out.join("figures/robustness.png").exists());
    std::fs::remove_dir_all(&out).unwrap();
}
