//! The paper's study: a snapshot of its metrics, step convergence, and the empirical H∞ battery
//! on every shipped arm with n <= 3.

use std::path::Path;

use hinfgen::Arm;
use hinfgen::study::{self, Study};
use hinfgen::trajectory::Trajectory;

type Paper = hinfgen::arm::Paper2link;

fn paper_study(step: f64) -> Study<2> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/design/studies/paper.toml");
    let mut file = study::load(Path::new(path)).expect("study file");
    file.step = step;
    Study::new(file, "design/studies/paper.toml").expect("valid study")
}

/// Significant digits kept in the snapshot: enough to show any change to the dynamics,
/// friction or controllers, few enough to be stable across platforms' libm.
const DIGITS: usize = 4;

#[test]
fn paper_study_metrics_snapshot() {
    let s = paper_study(1e-4);
    let runs = s.run::<Paper>(|_| {}).expect("runs");
    assert_eq!(runs.len(), 15);
    let text: String = runs
        .iter()
        .map(|r| format!("{}/{}: {}\n", r.controller.name, r.case.name, study::rounded(&r.run.metrics, DIGITS - 1)))
        .collect();
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path("snapshots");
    settings.set_prepend_module_to_snapshot(false);
    settings.bind(|| insta::assert_snapshot!("paper_study_metrics", text));
}

/// Relative change of the Table 1 metrics allowed when the step is halved.
const CONVERGENCE_RTOL: f64 = 1e-3;

#[test]
fn halving_the_step_leaves_table_1_unchanged() {
    let coarse = paper_study(1e-4).run::<Paper>(|_| {}).unwrap();
    let fine = paper_study(5e-5).run::<Paper>(|_| {}).unwrap();
    for (a, b) in coarse.iter().zip(&fine) {
        if a.case.name == "nominal" {
            continue; // errors at round-off level (1e-12 rad): relative changes mean nothing
        }
        for i in 0..2 {
            for (what, x, y) in [
                ("max|e|", a.run.metrics.max_e[i], b.run.metrics.max_e[i]),
                ("L2", a.run.metrics.l2_e[i], b.run.metrics.l2_e[i]),
            ] {
                let rel = (x - y).abs() / y.abs();
                assert!(
                    rel < CONVERGENCE_RTOL,
                    "{}/{} {what} joint {}: {x:e} at h, {y:e} at h/2 ({rel:.2e})",
                    a.controller.name,
                    a.case.name,
                    i + 1
                );
            }
        }
    }
}

#[test]
fn nominal_case_tracks_to_round_off() {
    let runs = paper_study(1e-4).run::<Paper>(|_| {}).unwrap();
    for r in runs.iter().filter(|r| r.case.name == "nominal") {
        assert!(r.run.metrics.max_e.iter().all(|e| *e < 1e-9), "{}: {:?}", r.controller.name, r.run.metrics.max_e);
    }
}

fn check_battery<A: Arm<N>, const N: usize>(
    trajectory: &Trajectory<N>,
    td: [f64; N],
    rs: &[f64],
    h: f64,
    study: Option<&Study<N>>,
) {
    let results =
        study::run_battery::<A, N>(&hinfgen::ControllerDesign::compiled::<A>(), trajectory, td, rs, 1.5, h, study)
            .expect("battery runs");
    assert!(results.len() >= 21 * (rs.len() + 1));
    for b in &results {
        assert!(b.ratio > 0.0 && b.ratio.is_finite(), "{}: {} / {}: ratio {}", A::NAME, b.law, b.signal, b.ratio);
        assert!(
            b.ratio <= b.gamma,
            "{}: {} / {}: ‖z‖/‖w‖ = {:e} > γ* = {:e}",
            A::NAME,
            b.law,
            b.signal,
            b.ratio,
            b.gamma
        );
    }
}

#[test]
fn battery_paper_arm() {
    let s = paper_study(1e-4);
    check_battery::<Paper, 2>(&s.trajectory, s.td, &[1.0, 1e-6], 1e-4, Some(&s));
}

#[test]
fn battery_planar_3link() {
    let tr = Trajectory::Cubic { q0: [0.0; 3], qf: [0.8, -0.5, 0.4], tf: 1.0 };
    // The light arm makes the H∞ loop stiff: its fastest rate scales like (1/r) M(q)⁻² P₂₂,
    // about 1e5 /s at r = 1, so RK4 needs h well below 1e-4 s here.
    check_battery::<hinfgen::arm::Planar3link, 3>(&tr, [5.0, -3.0, 2.0], &[1.0, 100.0], 1e-5, None);
}

/// A study of a three-link arm gets figures for every joint, not just the first two.
#[test]
fn every_joint_gets_its_figures() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/design/studies/paper.toml")).unwrap();
    let three = text
        .replace("arm = \"paper_2link\"", "arm = \"planar_3link\"")
        .replace("horizon = 2.0 ", "horizon = 0.2 ")
        .replace("q0_deg = [10.0, 15.0]", "q0_deg = [10.0, 15.0, 5.0]")
        .replace("qf_deg = [75.0, 65.0]", "qf_deg = [20.0, 25.0, 15.0]")
        .replace("tf = 1.0 ", "tf = 0.1 ")
        .replace("td = [-10.0, 20.0]", "td = [-1.0, 2.0, 0.5]")
        .replace("step = 1e-4 ", "step = 1e-5 ")
        .replace("norm_sampling = 1e-3 ", "norm_sampling = 1e-4 ")
        .replace("sigma0 = [1.0, 1.2]", "sigma0 = [1.0, 1.2, 1.0]")
        .replace("sigma1 = [1.0, 1.0]", "sigma1 = [1.0, 1.0, 1.0]")
        .replace("sigma2 = [1.0, 1.0]", "sigma2 = [1.0, 1.0, 1.0]")
        .replace("fc = [5.0, 1.0]", "fc = [5.0, 1.0, 1.0]")
        .replace("fs = [1.0, 1.0]", "fs = [1.0, 1.0, 1.0]")
        .replace("vs = [0.01, 0.01]", "vs = [0.01, 0.01, 0.01]");
    let doc: hinfgen::study::StudyFile = toml::from_str(&three).expect("a valid study");
    // r = 1e-6 would need a far smaller step on this light arm: computed torque and r = 1 suffice.
    let controllers = doc.controllers.iter().filter(|c| c.name != "hinf_designed").cloned().collect();
    let files = hinfgen::study::StudyFile { paper_table: vec![], battery: None, notes: None, controllers, ..doc };
    let study = hinfgen::study::Study::<3>::new(files, "three.toml").expect("valid for planar_3link");
    let runs = study.run::<hinfgen::arm::Planar3link>(|_| {}).expect("runs");
    let out = std::env::temp_dir().join(format!("hinfgen-three-{}", std::process::id()));
    hinfgen::report::write::<hinfgen::arm::Planar3link, 3>(&study, &runs, &[], &out).expect("report");
    for j in 1..=3 {
        assert!(out.join(format!("figures/fig{j}_trajectory_q{j}.svg")).exists(), "trajectory of joint {j}");
    }
    let names: Vec<String> = std::fs::read_dir(out.join("figures"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    for c in ["ctc", "hinf"] {
        for what in ["e", "ed"] {
            for j in 1..=3 {
                let suffix = format!("_{c}_{what}_joint{j}.svg");
                assert!(names.iter().any(|n| n.ends_with(&suffix)), "missing *{suffix} in {names:?}");
            }
        }
    }
    std::fs::remove_dir_all(&out).unwrap();
}

/// A `[plant]` table makes the simulated arm differ from the controller's model: computed torque
/// no longer tracks exactly with w = 0, and the error grows with the mismatch.
#[test]
fn plant_table_simulates_a_mismatched_arm() {
    let max_e = |scale: Option<Vec<f64>>| {
        let mut s = paper_study(1e-4);
        s.file.plant = scale
            .map(|v| study::PlantFile { scale: [("mass".to_owned(), v)].into_iter().collect(), ..Default::default() });
        s.file.cases.retain(|c| c.name == "nominal");
        s.file.controllers.retain(|c| c.name == "ctc");
        let runs = s.run::<Paper>(|_| {}).expect("runs");
        runs[0].run.metrics.max_e.iter().fold(0.0_f64, |a, b| a.max(*b))
    };
    let nominal = max_e(None);
    let ten = max_e(Some(vec![1.0, 1.1]));
    let twenty = max_e(Some(vec![1.0, 1.2]));
    assert!(nominal < 1e-10, "{nominal:e}");
    assert!(ten > 1e-4 && twenty > 1.5 * ten, "{ten:e} {twenty:e}");
}

#[test]
fn plant_table_errors_name_the_field() {
    let mut s = paper_study(1e-4);
    for (name, v, want) in [
        (
            "thickness",
            vec![1.0, 1.0],
            "plant.scale.thickness: unknown parameter; this arm has mass, length, com, inertia",
        ),
        ("mass", vec![1.0], "plant.scale.mass: must have 2 factors (one per link), got 1"),
        ("inertia", vec![1.0, -1.0], "plant.scale.inertia: factors must be finite and > 0"),
    ] {
        s.file.plant =
            Some(study::PlantFile { scale: [(name.to_owned(), v)].into_iter().collect(), ..Default::default() });
        let err = s.run::<Paper>(|_| {}).unwrap_err().to_string();
        assert!(err.contains(want), "{err}");
    }
}

/// `control_period` runs the study's controllers sampled with zero-order hold: the runs differ
/// from the continuous ones, the longer the period the more, and bad periods are refused.
#[test]
fn a_study_runs_its_controllers_at_a_control_period() {
    let max_e2 = |period: Option<f64>| {
        let mut s = paper_study(1e-4);
        s.file.control_period = period;
        s.file.cases.retain(|c| c.name == "td");
        s.file.controllers.retain(|c| c.name == "hinf_designed");
        s.file.paper_table.clear();
        let s = Study::new(s.file, "design/studies/paper.toml").expect("valid study");
        s.run::<Paper>(|_| {}).expect("runs")[0].run.metrics.max_e[1]
    };
    let (continuous, fast, slow) = (max_e2(None), max_e2(Some(5e-4)), max_e2(Some(2e-3)));
    assert!(fast != continuous && (fast - continuous).abs() < (slow - continuous).abs(), "{continuous} {fast} {slow}");
    for (period, want) in [
        (-1.0, "control_period: must be finite and > 0"),
        (1.5e-4, "control_period: must be a whole number (>= 1) of RK4 steps (0.0001 s), got 0.00015 s"),
        (5e-5, "control_period: must be a whole number (>= 1) of RK4 steps"),
    ] {
        let mut f = paper_study(1e-4).file;
        f.control_period = Some(period);
        let e = Study::<2>::new(f, "design/studies/paper.toml").err().expect("an error").to_string();
        assert!(e.contains(want), "{e}");
    }
}

/// `run_study` is the library call behind `hinfgen study`: the study's runs, then its battery,
/// reported to a `Progress` as they go.
#[test]
fn run_study_runs_the_study_and_its_battery() {
    use std::sync::atomic::{AtomicUsize, Ordering};
    #[derive(Default)]
    struct Count {
        total: AtomicUsize,
        done: AtomicUsize,
        laws: AtomicUsize,
    }
    impl study::Progress for Count {
        fn runs_started(&self, total: usize) {
            self.total.store(total, Ordering::Relaxed);
        }
        fn run_done(&self, _: &str) {
            self.done.fetch_add(1, Ordering::Relaxed);
        }
        fn battery_started(&self, laws: usize, _: usize) {
            self.laws.store(laws, Ordering::Relaxed);
        }
    }
    let mut s = paper_study(1e-3);
    s.file.battery = Some(study::BatteryFile { r: vec![1.0] });
    let count = Count::default();
    let options = study::RunOptions { uncertainty: false, ..study::RunOptions::default() };
    let results = study::run_study::<Paper, 2>(&s, &options, &count).expect("runs");
    let runs = s.run::<Paper>(|_| {}).expect("runs");
    assert_eq!(results.runs.len(), runs.len());
    for (a, b) in results.runs.iter().zip(&runs) {
        assert_eq!(a.run.metrics, b.run.metrics);
    }
    assert_eq!((count.total.into_inner(), count.done.into_inner()), (runs.len(), runs.len()));
    assert_eq!(count.laws.into_inner(), 2);
    assert_eq!(results.battery.len(), 2 * study::Battery::new::<Paper>(&s.trajectory, s.td, Some(&s)).signals.len());
    assert!(results.battery.iter().all(|b| b.ratio <= b.gamma), "{:?}", results.battery);
    assert!(results.sweep.is_none());
}

#[test]
fn a_diverging_battery_run_names_its_law_and_signal() {
    let s = paper_study(1e-4);
    let err =
        study::run_battery::<Paper, 2>(&s.design::<Paper>(), &s.trajectory, [1e9, -1e9], &[1e-6], 0.5, 1e-4, Some(&s))
            .expect_err("a 1e9 N m disturbance drives the arm past the divergence bound");
    let text = err.to_string();
    assert_eq!(err.law, "computed torque", "the first law of the battery diverges first: {text}");
    assert!(
        text.starts_with(&format!("H∞ battery, law computed torque, signal {}: diverged at t = ", err.signal)),
        "{text}"
    );
    assert_eq!(text.lines().count(), 1, "{text}");
}

/// The paper study with one case, `case` (a `[[cases]]` table's body), written with `files`
/// (name, text) into a temporary folder of its own; returns the validated study.
fn study_with_case(tag: &str, case: &str, files: &[(&str, &str)]) -> Result<Study<2>, String> {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/design/studies/paper.toml")).unwrap();
    let head = &text[..text.find("[[cases]]").unwrap()];
    let body = format!("{}[[cases]]\nname = \"probe\"\nlabel = \"probe\"\n{case}\n", head.replace("notes = ", "# "));
    let dir = std::env::temp_dir().join(format!("hinfgen-study-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("w")).unwrap();
    for (name, content) in files {
        std::fs::write(dir.join(name), content).unwrap();
    }
    let path = dir.join("study.toml");
    std::fs::write(&path, body).unwrap();
    let result = study::load(&path).map_err(|e| e.to_string()).and_then(|f| {
        let p = path.display().to_string();
        Study::<2>::new(f, &p).map_err(|e| e.to_string())
    });
    std::fs::remove_dir_all(&dir).unwrap();
    result
}

/// A case's `disturbance = [...]`: every kind of signal, summed with T_d when `td = true`, the CSV
/// read relative to the study file; the runs' w is that sum.
#[test]
fn a_case_sums_td_and_its_own_disturbance_signals() {
    let case = r#"td = true
friction = "none"
disturbance = [
  { kind = "constant", value = [1.0, -1.0] },
  { kind = "step", at = 0.5, value = [2.0, 0.0] },
  { kind = "pulse", at = 1.0, duration = 0.25, value = [0.0, 4.0] },
  { kind = "sinusoid", amplitude = [1.0, 2.0], frequency = 2.0, phase = 0.5 },
  { kind = "chirp", amplitude = [0.5, 0.5], f0 = 0.1, f1 = 5.0, duration = 1.0 },
  { kind = "noise", rms = [0.3, 0.2], cutoff = 5.0, seed = 7 },
  { kind = "csv", path = "w/series.csv" },
]"#;
    let csv = "t,w1,w2\n0,0,0\n1,10,-10\n2,0,0\n";
    let s = study_with_case("kinds", case, &[("w/series.csv", csv)]).expect("a valid study");
    let d = s.disturbances(&s.file.cases[0]);
    // T_d, the constant, step, the pulse's two steps, sinusoid, chirp, noise and the series.
    assert_eq!(d.len(), 9, "{d:?}");
    let w = |t: f64| hinfgen::disturbance::total(&d, t);
    let smooth = |t: f64| -> [f64; 2] {
        let sin = (2.0 * std::f64::consts::PI * 2.0 * t + 0.5).sin();
        let chirp = d[6].at(t);
        let noise = d[7].at(t);
        core::array::from_fn(|i| [1.0, 2.0][i] * sin + chirp[i] + noise[i])
    };
    for (t, steps, series) in [
        (0.25, [0.0, 0.0], [2.5, -2.5]),
        (0.75, [2.0, 0.0], [7.5, -7.5]),
        (1.1, [2.0, 4.0], [9.0, -9.0]),
        (1.5, [2.0, 0.0], [5.0, -5.0]),
    ] {
        let want: [f64; 2] =
            core::array::from_fn(|i| [-10.0, 20.0][i] + [1.0, -1.0][i] + steps[i] + series[i] + smooth(t)[i]);
        let got = w(t);
        assert!((got[0] - want[0]).abs() < 1e-12 && (got[1] - want[1]).abs() < 1e-12, "t = {t}: {got:?} != {want:?}");
    }
    assert!(d[7].at(0.3) != [0.0; 2], "the seeded noise is not zero");
    // Without friction, every run's w is the case's disturbance.
    let mut s = s;
    s.file.controllers.retain(|c| c.name == "ctc");
    s.file.paper_table.clear();
    let runs = s.run::<Paper>(|_| {}).expect("runs");
    for sample in runs[0].run.samples.iter().step_by(997) {
        let want = w(sample.t);
        assert!((sample.w[0] - want[0]).abs() < 1e-12 && (sample.w[1] - want[1]).abs() < 1e-12, "{}", sample.t);
    }
    // A case without T_d or signals has w = 0; td may be left out.
    let quiet = study_with_case("quiet", "friction = \"none\"", &[]).expect("a valid study");
    assert!(quiet.disturbances(&quiet.file.cases[0]).is_empty());
}

/// Every bad disturbance signal is one line naming the study file, the case, the signal and the
/// field, with what is allowed.
#[test]
fn bad_case_disturbances_are_one_line_errors() {
    for (signal, want) in [
        (
            r#"{ kind = "step", at = -1.0, value = [1.0, 2.0] }"#,
            "cases[0].disturbance[0].at: must be finite and >= 0 [s] (a step), got -1",
        ),
        (
            r#"{ kind = "constant", value = [1.0] }"#,
            "cases[0].disturbance[0].value: must list 2 values (one per joint of arm paper_2link), got 1",
        ),
        (
            r#"{ kind = "pulse", at = 0.5, duration = 0.0, value = [1.0, 2.0] }"#,
            "cases[0].disturbance[0].duration: must be finite and > 0 [s] (a pulse), got 0",
        ),
        (
            r#"{ kind = "sinusoid", amplitude = [1.0, 2.0], frequency = -1.0 }"#,
            "cases[0].disturbance[0].frequency: must be finite and > 0 [Hz] (a sinusoid), got -1",
        ),
        (
            r#"{ kind = "chirp", amplitude = [1.0, 2.0], f0 = -0.1, f1 = 5.0, duration = 1.0 }"#,
            "cases[0].disturbance[0].f0: must be finite and >= 0 [Hz] (a chirp), got -0.1",
        ),
        (
            r#"{ kind = "noise", rms = [1.0, -2.0], cutoff = 5.0, seed = 1 }"#,
            "cases[0].disturbance[0].rms: must be >= 0 [N m], got -2",
        ),
        (
            r#"{ kind = "noise", rms = [1.0, 2.0], cutoff = 0.0, seed = 1 }"#,
            "cases[0].disturbance[0].cutoff: must be finite and > 0 [Hz] (a noise), got 0",
        ),
        (r#"{ kind = "csv", path = "missing.csv" }"#, "cases[0].disturbance[0].path: "),
        (r#"{ kind = "csv", path = "bad.csv" }"#, "cases[0].disturbance[0].path: "),
        (
            r#"{ kind = "ramp", value = [1.0, 2.0] }"#,
            "unknown variant `ramp`, expected one of `constant`, `step`, `pulse`, `sinusoid`, `chirp`, `noise`, `csv`",
        ),
        (r#"{ kind = "step", value = [1.0, 2.0] }"#, "missing field `at`"),
        (
            r#"{ kind = "step", at = 1.0, value = [1.0, 2.0], colour = 1 }"#,
            "unknown field `colour`, expected `at` or `value`",
        ),
    ] {
        let case = format!("friction = \"none\"\ndisturbance = [{signal}]");
        let err = study_with_case("bad", &case, &[("bad.csv", "t,w1\n0,1\n")]).err().expect(signal);
        assert!(err.contains(want), "{signal}: {err}");
        assert!(err.contains("study.toml: "), "{err}");
        assert_eq!(err.lines().count(), 1, "{err}");
    }
    let err = study_with_case(
        "missing",
        r#"friction = "none"
disturbance = [{ kind = "csv", path = "missing.csv" }]"#,
        &[],
    )
    .err()
    .unwrap();
    assert!(err.contains("missing.csv: cannot read"), "{err}");
    let err = study_with_case(
        "badcsv",
        r#"friction = "none"
disturbance = [{ kind = "csv", path = "bad.csv" }]"#,
        &[("bad.csv", "t,w1\n0,1\n")],
    )
    .err()
    .unwrap();
    assert!(err.contains("bad.csv:2: expected 3 columns (t, w1..w2), got 2"), "{err}");
}

/// `td = true` needs a T_d: a study without `[disturbance]` may only use its cases' own signals.
#[test]
fn td_needs_the_disturbance_table() {
    let mut f = paper_study(1e-4).file;
    f.notes = None;
    f.disturbance.td = None;
    let e = Study::<2>::new(f.clone(), "s.toml").err().expect("an error").to_string();
    assert!(e.contains("s.toml: cases[1].td: needs the [disturbance] table's td"), "{e}");
    f.cases.iter_mut().for_each(|c| c.td = false);
    let s = Study::<2>::new(f, "s.toml").expect("valid without T_d");
    assert_eq!(s.td, [0.0; 2]);
}

/// `effort = [...]` replaces the arm's torque limits: the runs saturate there, and bad limits are
/// refused.
#[test]
fn a_study_effort_limits_the_runs_torques() {
    let mut f = paper_study(1e-4).file;
    f.notes = None;
    f.controllers.retain(|c| c.name == "ctc");
    f.cases.retain(|c| c.name == "td");
    f.paper_table.clear();
    f.effort = Some(vec![3000.0, 2000.0]);
    let s = Study::<2>::new(f.clone(), "s.toml").expect("valid");
    assert_eq!(s.effort::<Paper>(), [3000.0, 2000.0]);
    let m = s.run::<Paper>(|_| {}).expect("runs")[0].run.metrics;
    assert!(m.peak_tau == [3000.0, 2000.0], "{:?}", m.peak_tau);
    assert!(m.saturated[0] > 0.0 && m.saturated[1] > 0.0, "{:?}", m.saturated);
    // Without it, the arm's limits, which the paper's move does not reach.
    f.effort = None;
    let m = Study::<2>::new(f.clone(), "s.toml").unwrap().run::<Paper>(|_| {}).unwrap()[0].run.metrics;
    assert!(m.peak_tau[0] > 3000.0 && m.peak_tau[1] > 2000.0 && m.saturated == [0.0; 2], "{:?}", m.peak_tau);
    for (v, want) in [
        (vec![1.0], "s.toml: effort: must list 2 values (one per joint of arm paper_2link), got 1"),
        (vec![1.0, -1.0], "s.toml: effort: torque limits must be > 0 [N m], got -1"),
        (vec![0.0, 1.0], "s.toml: effort: torque limits must be > 0 [N m], got 0"),
        (vec![f64::INFINITY, 1.0], "s.toml: effort: values must be finite"),
    ] {
        f.effort = Some(v);
        let e = Study::<2>::new(f.clone(), "s.toml").err().expect("an error").to_string();
        assert!(e.contains(want), "{e}");
    }
}

/// The trajectory must end within the horizon.
#[test]
fn a_trajectory_past_the_horizon_is_refused() {
    let mut f = paper_study(1e-4).file;
    f.notes = None;
    f.horizon = 0.5;
    let e = Study::<2>::new(f.clone(), "s.toml").err().expect("an error").to_string();
    assert!(
        e.contains("s.toml: trajectory.tf: the trajectory ends at t = 1 s, after the horizon 0.5 s: it must end at or before it"),
        "{e}"
    );
    f.horizon = 1.0;
    Study::<2>::new(f, "s.toml").expect("a trajectory may end at the horizon");
}

/// The battery's amplitude scales with the arm: max |T_d|, with a floor that is a share of the
/// arm's gravity torques (else its effort limits, else its inertia), never an absolute number of
/// N·m, so a light arm with a light T_d gets a light battery.
#[test]
fn the_battery_amplitude_scales_with_the_arm() {
    use hinfgen::study::{AMPLITUDE_FLOOR, TorqueScale, amplitude};
    let inf = f64::INFINITY;
    // A heavy arm: T_d dominates, as in every shipped study (the paper's is 20 N·m).
    let g = [[-136.0, -101.0], [50.0, 20.0]];
    let m = [[320.0, 160.0], [320.0, 160.0]];
    let heavy = amplitude(&[-10.0, 20.0], &g, &[inf, inf], &m);
    assert_eq!((heavy.value, heavy.from_td, heavy.kind), (20.0, true, TorqueScale::Gravity));
    // The same arm 1e-4 as heavy with a T_d 1e-4 as large: everything scales, nothing is floored at 1 N·m.
    let k = 1e-4;
    let scaled = |rows: &[[f64; 2]; 2]| rows.map(|r| r.map(|x| x * k));
    let light = amplitude(&[-10.0 * k, 20.0 * k], &scaled(&g), &[inf, inf], &scaled(&m));
    assert!((light.value - 20.0 * k).abs() < 1e-15 && light.from_td, "{light:?}");
    // Without T_d, the floor: a share of the largest gravity torque.
    let floor = amplitude(&[0.0; 2], &scaled(&g), &[inf, inf], &scaled(&m));
    assert!((floor.value - AMPLITUDE_FLOOR * 136.0 * k).abs() < 1e-15 && !floor.from_td, "{floor:?}");
    // No gravity torque at the reference's ends: the effort limits, else the inertia.
    let zero = [[0.0; 2]; 2];
    let e = amplitude(&[0.0; 2], &zero, &[3.0 * k, inf], &scaled(&m));
    assert!((e.value - AMPLITUDE_FLOOR * 3.0 * k).abs() < 1e-18 && e.kind == TorqueScale::Effort, "{e:?}");
    let i = amplitude(&[0.0; 2], &zero, &[inf, inf], &scaled(&m));
    assert!((i.value - AMPLITUDE_FLOOR * 320.0 * k).abs() < 1e-15 && i.kind == TorqueScale::Inertia, "{i:?}");
    // On the arm: the paper study's battery keeps its 20 N·m, so its results keep their meaning.
    let s = paper_study(1e-4);
    assert_eq!(study::Battery::new::<Paper>(&s.trajectory, s.td, Some(&s)).amplitude.value, 20.0);
}

/// The shipped studies of arms designed for a controller period run their controllers at it,
/// sampled with zero-order hold (the battery stays continuous, as the certificate is).
#[test]
fn shipped_studies_run_at_their_arms_control_period() {
    fn check<A: Arm<N>, const N: usize>(file: &str, period: f64) {
        let path = format!("{}/design/studies/{file}", env!("CARGO_MANIFEST_DIR"));
        let mut f = study::load(Path::new(&path)).expect("study file");
        assert_eq!(f.control_period, Some(period), "{file}");
        assert!(period <= A::MAX_CONTROL_PERIOD, "{file}: {period} > {}", A::MAX_CONTROL_PERIOD);
        f.controllers.retain(|c| c.name == "hinf");
        f.cases.retain(|c| c.name == "td");
        let s = Study::<N>::new(f, &path).expect("valid");
        let run = &s.run::<A>(|_| {}).expect("runs")[0].run;
        // The command is held: the samples of the first period show the command of t = 0, and
        // the next period's sample a new one.
        let every = (period / s.file.step).round() as usize;
        assert!(every >= 2, "{file}");
        assert!(run.samples[1..=every].iter().all(|x| x.tau == run.samples[0].tau), "{file}");
        assert!(run.samples[every + 1].tau != run.samples[0].tau, "{file}");
    }
    check::<hinfgen::arm::Ur5, 6>("ur5.toml", 2e-3);
    check::<hinfgen::arm::Planar4link, 4>("planar_4link.toml", 1e-3);
}

/// A redesign with the arm's own gains and weights reproduces design/'s P (the Lyapunov solve in
/// Rust against SciPy's) and its β* from below (sampling and coordinate search against design/'s
/// grid or multistart), for a planar arm and a URDF arm.
fn redesign_reproduces<A: hinfgen::Arm<N>, const N: usize>(beta_rtol: f64) {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("design/ir");
    let base = hinfgen::study::read_design::<A, N>(&dir).unwrap();
    let square = |m: &[[f64; N]; N]| m.iter().map(|r| r.to_vec()).collect::<Vec<_>>();
    let same = hinfgen::controller::Overrides {
        kp: Some(square(&base.gains.kp)),
        kv: Some(square(&base.gains.kv)),
        q: base.q.clone(),
        w: Some(base.w.clone()),
        r: None,
    };
    let again = base.redesigned::<A>(&same).expect("the arm's own design");
    let (p, p0) = (again.p.clone().unwrap(), base.p.clone().unwrap());
    let scale = p0.iter().flatten().fold(0.0_f64, |a, x| a.max(x.abs()));
    for (row, row0) in p.iter().zip(&p0) {
        for (x, x0) in row.iter().zip(row0) {
            assert!((x - x0).abs() <= 1e-10 * scale, "{}: P {x} against design/'s {x0}", A::NAME);
        }
    }
    assert!(
        again.beta_star <= base.beta_star * (1.0 + 1e-9),
        "{}: {} > β* {}",
        A::NAME,
        again.beta_star,
        base.beta_star
    );
    assert!(
        again.beta_star >= base.beta_star * (1.0 - beta_rtol),
        "{}: {} << β* {}",
        A::NAME,
        again.beta_star,
        base.beta_star
    );
}

#[test]
fn a_redesign_with_the_arms_own_gains_reproduces_p_and_beta_star() {
    redesign_reproduces::<hinfgen::arm::Paper2link, 2>(1e-9);
    redesign_reproduces::<hinfgen::arm::Planar3link, 3>(1e-6);
    redesign_reproduces::<hinfgen::arm::Ur5, 6>(1e-3);
}

/// A study controller with gains of its own runs a redesign: stiffer gains shrink the error,
/// the report lists the redesign, and a bad override names its field.
#[test]
fn a_controller_with_its_own_gains_runs_a_redesign() {
    let base = paper_study(1e-4);
    let mut file = base.file.clone();
    let mut stiff = file.controllers.iter().find(|c| c.name == "ctc").unwrap().clone();
    stiff.name = "ctc_stiff".into();
    stiff.kp = Some(hinfgen::study::GainFile::Scalar(400.0));
    stiff.kv = Some(hinfgen::study::GainFile::Diagonal(vec![40.0, 40.0]));
    file.controllers.push(stiff.clone());
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("design/ir");
    let design = hinfgen::study::read_design::<Paper, 2>(&dir).unwrap();
    let s = Study::<2>::new(file.clone(), "design/studies/paper.toml").unwrap().with_design(design.clone());
    let d = s.controller_design::<Paper>(&stiff).unwrap();
    assert_eq!(d.gains.kp, [[400.0, 0.0], [0.0, 400.0]]);
    assert!(matches!(d.source, hinfgen::controller::DesignSource::Redesigned { .. }));
    let runs = s.run::<Paper>(|_| {}).unwrap();
    let max_e = |name: &str| {
        let r = runs.iter().find(|r| r.controller.name == name && r.case.name == "td").unwrap();
        r.run.metrics.max_e.iter().fold(0.0_f64, |a, b| a.max(*b))
    };
    assert!(max_e("ctc_stiff") < 0.5 * max_e("ctc"), "{} vs {}", max_e("ctc_stiff"), max_e("ctc"));
    let mut bad = file.clone();
    bad.controllers.last_mut().unwrap().kp = Some(hinfgen::study::GainFile::Diagonal(vec![400.0, -1.0]));
    let s = Study::<2>::new(bad, "design/studies/paper.toml").unwrap().with_design(design);
    let err = s.run::<Paper>(|_| {}).expect_err("a negative gain").to_string();
    assert!(
        err.starts_with(&format!(
            "design/studies/paper.toml: controllers[{}].kp: must be symmetric positive definite",
            file.controllers.len() - 1
        )),
        "{err}"
    );
}

/// A light arm's battery: the SO-101's servos stall at 2.94 N·m; its battery follows its T_d
/// (0.3 N·m at most) instead of a fixed 1 N·m, and keeps every ratio under γ*.
#[test]
fn a_light_arms_battery_follows_its_scale() {
    type So101 = hinfgen::arm::So101;
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/design/studies/so101.toml");
    let s = Study::<5>::new(study::load(Path::new(path)).unwrap(), path).expect("valid");
    let b = study::Battery::new::<So101>(&s.trajectory, s.td, Some(&s));
    assert!(b.amplitude.value < 0.5 && b.amplitude.from_td, "{:?}", b.amplitude);
    let rs = &s.file.battery.as_ref().expect("a [battery] table").r;
    let results = study::run_battery::<So101, 5>(
        &s.design::<So101>(),
        &s.trajectory,
        s.td,
        rs,
        s.file.horizon,
        s.file.step,
        Some(&s),
    )
    .expect("the light battery runs");
    assert_eq!(results.len(), 2 * b.signals.len());
    for r in &results {
        assert!(r.ratio > 0.0 && r.ratio <= r.gamma, "{} / {}: {} > γ* {}", r.law, r.signal, r.ratio, r.gamma);
    }
}

/// A step beyond RK4's stability region for a controller's loop is refused before anything
/// runs, naming `step`, the controller and the longest step that could work; a battery law
/// too stiff for the step is refused the same way.
#[test]
fn an_rk4_step_too_long_for_a_stiff_loop_is_refused() {
    let base = paper_study(1e-4);
    let mut file = base.file.clone();
    let mut stiff = file.controllers.iter().find(|c| c.law == study::LawKind::Hinf).unwrap().clone();
    stiff.name = "hinf_stiff".into();
    stiff.r = Some(1e-12);
    file.controllers.push(stiff);
    let s = Study::<2>::new(file.clone(), "design/studies/paper.toml").unwrap();
    let err = s.run::<Paper>(|_| {}).expect_err("a loop far too fast for the step").to_string();
    assert!(
        err.starts_with("design/studies/paper.toml: step: RK4 at 0.0001 s is unstable for controller hinf_stiff:"),
        "{err}"
    );
    let bound: f64 = err.split("must be at most ").nth(1).unwrap().split(' ').next().unwrap().parse().unwrap();
    assert!(bound < 1e-6, "{err}");
    // The shipped paper study's own laws (r down to 1e-6) pass.
    assert!(Study::<2>::new(base.file.clone(), "design/studies/paper.toml").unwrap().run::<Paper>(|_| {}).is_ok());
}
