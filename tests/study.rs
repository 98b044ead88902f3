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
    assert_eq!(results.battery.len(), 2 * study::battery::<Paper, 2>(s.td, Some(&s)).len());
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
