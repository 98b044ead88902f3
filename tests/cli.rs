//! The `hinfgen` command line: its outputs and its error messages.

use std::process::Command;

fn hinfgen(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_hinfgen"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn bad_study(name: &str, from: &str, to: &str) -> String {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/design/studies/paper.toml")).unwrap();
    assert!(text.contains(from), "{from}");
    let path = std::env::temp_dir().join(format!("hinfgen-cli-{}-{name}.toml", std::process::id()));
    std::fs::write(&path, text.replacen(from, to, 1)).unwrap();
    path.display().to_string()
}

#[test]
fn eval_prints_the_model_as_json() {
    let (ok, out, err) = hinfgen(&["eval", "--arm", "paper_2link", "--q", "0.1,-0.2", "--qd", "0.5,0"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["arm"], "paper_2link");
    let m = &v["mass_matrix"];
    assert!((m[0][0].as_f64().unwrap() - 320.0).abs() < 1e-12);
    assert!((m[0][1].as_f64().unwrap() - 160.0 * (0.3_f64).cos()).abs() < 1e-12);
    assert_eq!(v["gravity"].as_array().unwrap().len(), 2);
}

#[test]
fn eval_prints_every_generated_function_of_the_state() {
    use hinfgen::Arm;
    type Ur5 = hinfgen::arm::Ur5;
    let q = "0.1,-0.2,0.3,0.1,0.2,0.3";
    let (ok, out, err) =
        hinfgen(&["eval", "--arm", "ur5", "--q", q, "--qd", "0.5,0,0,1,0,0", "--qdd-ref", "1,0,0,0,0,2"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    // The state, and the controller design the laws take (read from the arm's IR).
    let state = ["q", "qd", "q_ref", "qd_ref", "qdd_ref", "e", "ed", "kp", "kv", "p21", "p22", "r"];
    let mut printed = 0;
    for f in Ur5::FUNCTIONS {
        let given = f.inputs.iter().all(|name| state.contains(name));
        assert_eq!(v.get(f.name).is_some(), given, "{}: inputs {:?}", f.name, f.inputs);
        printed += usize::from(given);
    }
    // The functions of the state, the arm and the five state vectors; nothing else.
    assert_eq!(v.as_object().unwrap().len(), printed + 6, "{out}");
    // Every value agrees with the typed trait method it flattens (an N×N matrix row by row).
    let x = |s: &str| -> [f64; 6] { core::array::from_fn(|i| s.split(',').nth(i).unwrap().parse().unwrap()) };
    let (q, qd) = (x(q), x("0.5,0,0,1,0,0"));
    let m = Ur5::mass_matrix(&q);
    assert_eq!(v["mass_matrix"][1][4].as_f64().unwrap(), m[1][4]);
    assert_eq!(v["coriolis_vector"][2].as_f64().unwrap(), Ur5::coriolis_vector(&q, &qd)[2]);
    assert_eq!(v["kinetic_energy"].as_f64().unwrap(), Ur5::kinetic_energy(&q, &qd));
    let (q_ref, qdd_ref) = (q, x("1,0,0,0,0,2"));
    let tau = Ur5::computed_torque(&q, &qd, &q_ref, &qd, &qdd_ref, &Ur5::DESIGN);
    assert_eq!(v["computed_torque"][5].as_f64().unwrap(), tau[5]);
}

#[test]
fn run_prints_metrics_and_writes_csv() {
    let csv = std::env::temp_dir().join(format!("hinfgen-cli-{}.csv", std::process::id()));
    let (ok, out, err) = hinfgen(&[
        "run",
        "--arm",
        "paper_2link",
        "--controller",
        "hinf",
        "--friction",
        "lugre",
        "--horizon",
        "1",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    assert!(out.contains("paper_2link lugre: max|e|"), "{out}");
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.starts_with("t [s],q1 [rad],q2 [rad],qd1 [rad/s],qd2 [rad/s],q_ref1 [rad]"), "{text:.80}");
    assert_eq!(text.lines().count(), 10002);
}

#[test]
fn unknown_arm() {
    let (ok, _, err) = hinfgen(&["run", "--arm", "nope"]);
    assert!(!ok);
    assert!(
        err.contains(
            "error: --arm: unknown arm \"nope\"; generated arms are panda, paper_2link, planar_3link, planar_4link, planar_6link, so101, ur5"
        ),
        "{err}"
    );
}

#[test]
fn wrong_vector_length() {
    let (ok, _, err) = hinfgen(&["run", "--arm", "paper_2link", "--td", "1,2,3"]);
    assert!(!ok);
    assert!(err.contains("error: --td: expected 2 comma-separated values for this arm, got 3"), "{err}");
}

#[test]
fn bad_flag_value() {
    let (ok, _, err) = hinfgen(&["run", "--arm", "paper_2link", "--friction", "sticky"]);
    assert!(!ok);
    assert!(err.contains("invalid value 'sticky' for '--friction <FRICTION>'"), "{err}");
    assert!(err.contains("possible values: none, coulomb, dahl, lugre"), "{err}");
}

#[test]
fn horizon_must_be_whole_steps() {
    let (ok, out, err) = hinfgen(&["run", "--arm", "paper_2link", "--horizon", "1.00005", "--step", "1e-4"]);
    assert!(!ok && out.is_empty());
    assert!(
        err.contains("error: --horizon: must be a whole number of steps (--step 0.0001 s), got 1.00005 s"),
        "{err}"
    );
}

#[test]
fn r_needs_the_hinf_law() {
    let (ok, _, err) = hinfgen(&["run", "--arm", "paper_2link", "--controller", "ctc", "--r", "1"]);
    assert!(!ok);
    assert!(err.contains("error: --r: only allowed with --controller hinf"), "{err}");
}

#[test]
fn study_field_errors_name_file_and_field() {
    let cases = [
        (
            "td",
            "td = [-10.0, 20.0]",
            "td = [-10.0]",
            "disturbance.td: must list 2 values (one per joint of arm paper_2link), got 1",
        ),
        (
            "friction",
            "friction = \"coulomb\"",
            "friction = \"sticky\"",
            "line 59: unknown variant `sticky`, expected one of `none`, `coulomb`, `dahl`, `lugre` (in `friction = \"sticky\"`)",
        ),
        ("step", "step = 1e-4", "step = -1.0", "step: must be finite and > 0, got -1"),
        (
            "horizon",
            "horizon = 2.0",
            "horizon = 2.00005",
            "horizon: must be a whole number of steps (0.0001 s), got 2.00005 s",
        ),
        (
            "law",
            "law = \"ctc\"",
            "law = \"pid\"",
            "line 30: unknown variant `pid`, expected `ctc` or `hinf` (in `law = \"pid\"`)",
        ),
        (
            "precision",
            "law = \"ctc\"",
            "law = \"ctc\"\nprecision = \"f16\"",
            "line 31: unknown variant `f16`, expected `f64` or `f32` (in `precision = \"f16\"`)",
        ),
        ("arm", "arm = \"paper_2link\"", "arm = \"robot\"", "arm: unknown arm \"robot\"; generated arms are"),
        (
            "kind",
            "kind = \"cubic\"",
            "kind = \"spline\"",
            "line 11: unknown variant `spline`, expected one of `cubic`, `quintic`, `via_points` (in `kind = \"spline\"`)",
        ),
    ];
    for (name, from, to, want) in cases {
        let path = bad_study(name, from, to);
        let (ok, _, err) = hinfgen(&["study", &path, "--out", "/tmp/hinfgen-cli-never"]);
        assert!(!ok, "{name}");
        assert!(err.contains(&format!("error: {path}: {want}")), "{name}: {err}");
    }
    let path = bad_study("unknown", "horizon = 2.0", "horizon = 2.0\ncolour = 1");
    let (ok, _, err) = hinfgen(&["study", &path]);
    assert!(!ok && err.contains(&path) && err.contains("unknown field `colour`"), "{err}");
    assert!(!std::path::Path::new("/tmp/hinfgen-cli-never").exists());
}

#[test]
fn run_refuses_a_broken_or_foreign_study() {
    let broken = bad_study("run-broken", "step = 1e-4", "step = \"fast\"");
    let (ok, _, err) = hinfgen(&["run", "--arm", "paper_2link", "--horizon", "1", "--study", &broken]);
    assert!(!ok);
    assert!(err.contains(&format!("error: {broken}: line ")), "{err}");
    let (ok, _, err) =
        hinfgen(&["run", "--arm", "planar_3link", "--horizon", "1", "--study", "design/studies/paper.toml"]);
    assert!(!ok);
    assert!(
        err.contains("design/studies/paper.toml: arm: the study is for \"paper_2link\", not for --arm planar_3link"),
        "{err}"
    );
}

#[test]
fn a_csv_disturbance_replaces_the_default_td() {
    let dir = std::env::temp_dir().join(format!("hinfgen-cli-{}-csvtd", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let w = dir.join("zero.csv");
    std::fs::write(&w, "t,w1,w2\n0,0,0\n1,0,0\n").unwrap();
    let run = |extra: &[&str]| {
        let mut args = vec!["run", "--arm", "paper_2link", "--controller", "ctc", "--horizon", "1"];
        args.extend_from_slice(extra);
        let (ok, out, err) = hinfgen(&args);
        assert!(ok, "{err}");
        out
    };
    // A zero CSV disturbance alone: no T_d, so computed torque tracks to round-off.
    let csv_only = run(&["--disturbance-csv", w.to_str().unwrap()]);
    let explicit_zero = run(&["--td", "0,0"]);
    let default_td = run(&[]);
    let metrics = |out: &str| out.lines().find(|l| l.contains("max|e|")).unwrap().split_once(':').unwrap().1.to_owned();
    assert_eq!(metrics(&csv_only), metrics(&explicit_zero));
    assert_ne!(metrics(&csv_only), metrics(&default_td));
}

#[test]
fn run_prints_its_setup_and_validates_steps() {
    let (ok, out, err) = hinfgen(&["run", "--arm", "paper_2link", "--controller", "ctc", "--horizon", "1"]);
    assert!(ok, "{err}");
    assert!(out.contains("arm paper_2link (2 joints), law computed torque, certified γ* = "), "{out}");
    assert!(out.contains("study design/studies/paper.toml; T_d = [-10.0, 20.0] N m; friction none"), "{out}");
    assert!(out.contains("attenuation ‖z‖₂/‖w‖₂ = "), "{out}");
    // Small values keep their digits (computed torque without disturbance tracks to round-off).
    let (ok, out, _) =
        hinfgen(&["run", "--arm", "paper_2link", "--controller", "ctc", "--horizon", "1", "--td", "0,0"]);
    assert!(ok);
    let metrics = out.lines().find(|l| l.contains("max|e|")).unwrap();
    assert!(!metrics.contains("max|e| [0,") && metrics.contains("e-"), "{metrics}");
    let (ok, _, err) = hinfgen(&["run", "--arm", "paper_2link", "--step", "-1"]);
    assert!(!ok);
    assert!(err.contains("error: --step: must be finite and > 0 [s], got -1"), "{err}");
    let (ok, _, err) = hinfgen(&["run", "--arm", "paper_2link", "--step", "3e-4"]);
    assert!(!ok);
    assert!(
        err.contains("--step: RK4 needs the trajectory's breakpoint t = 1 s to be a whole number of steps"),
        "{err}"
    );
}

#[test]
fn a_closed_stdout_ends_quietly() {
    use std::process::Stdio;
    let mut child = Command::new(env!("CARGO_BIN_EXE_hinfgen"))
        .args(["run", "--arm", "paper_2link", "--horizon", "1"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take()); // like `| head -0`: the reader is gone before the first line
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn a_divergence_under_a_csv_disturbance_names_the_csv() {
    let dir = std::env::temp_dir().join(format!("hinfgen-cli-{}-csvdiv", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let w = dir.join("huge.csv");
    std::fs::write(&w, "t,w1,w2\n0,1e9,1e9\n1,1e9,1e9\n").unwrap();
    let (ok, _, err) =
        hinfgen(&["run", "--arm", "paper_2link", "--horizon", "1", "--disturbance-csv", w.to_str().unwrap()]);
    assert!(!ok);
    assert!(err.contains(&format!("(the disturbance includes {})", w.display())), "{err}");
}

#[test]
fn run_simulates_a_plant_apart_from_the_model() {
    let args = ["run", "--arm", "paper_2link", "--controller", "ctc", "--td", "0,0", "--horizon", "1"];
    let max_e = |out: &str| -> f64 {
        let line = out.lines().find(|l| l.contains("max|e| [")).expect("metrics line");
        let inner = &line[line.find("max|e| [").unwrap() + 8..];
        inner[..inner.find(']').unwrap()].split(", ").map(|x| x.parse::<f64>().unwrap()).fold(0.0, f64::max)
    };
    let (ok, nominal, err) = hinfgen(&args);
    assert!(ok, "{err}");
    assert!(nominal.contains("plant: the controller's model"), "{nominal}");
    assert!(nominal.contains("trajectory: cubic from [10, 15] to [75, 65] deg in 1 s"), "{nominal}");
    let (ok, heavy, err) = hinfgen(&[&args[..], &["--plant-scale", "mass=1,1.2"]].concat());
    assert!(ok, "{err}");
    assert!(heavy.contains("plant: mass × [1.0, 1.2]"), "{heavy}");
    let (ok, payload, err) = hinfgen(&[&args[..], &["--payload-mass", "2", "--payload-com", "4,0,0"]].concat());
    assert!(ok, "{err}");
    assert!(payload.contains("a 2 kg payload at [4.0, 0.0, 0.0] m on the last link"), "{payload}");
    // Computed torque tracks its own model exactly; a heavier plant leaves an error.
    assert!(max_e(&nominal) < 1e-10, "{nominal}");
    assert!(max_e(&heavy) > 1e-4 && max_e(&payload) > 1e-4, "{heavy}\n{payload}");
}

#[test]
fn eval_names_the_value_that_is_not_finite() {
    let (ok, _, err) = hinfgen(&["eval", "--arm", "paper_2link", "--q", "0.1,nan"]);
    assert!(!ok && err.trim_end() == "error: --q: value 2 is NaN; values must be finite", "{err}");
}

#[test]
fn plant_flag_errors_name_the_flag() {
    let base = ["run", "--arm", "paper_2link", "--horizon", "1"];
    for (extra, want) in [
        (
            &["--plant-scale", "thickness=1,1"][..],
            "--plant-scale thickness: unknown parameter; this arm has mass, length, com, inertia",
        ),
        (&["--plant-scale", "mass"][..], "--plant-scale: expected NAME=V1,V2,..., got \"mass\""),
        (&["--plant-scale", "mass=1,x"][..], "--plant-scale mass: \"x\" is not a number"),
        (&["--plant-scale", "mass=1,-1"][..], "--plant-scale mass: factors must be finite and > 0"),
        (&["--plant-set", "mass=1"][..], "--plant-set mass: needs 2 values (1 per link, 2 links), got 1"),
        (&["--plant-set", "mass=1,-1"][..], "--plant-set mass[1]: a mass must be in [1e-6, 1e6] [kg], got -1e0"),
        (&["--plant-set", "mass=1,1e300"][..], "--plant-set mass[1]: a mass must be in [1e-6, 1e6] [kg], got 1e300"),
        (
            &["--plant-set", "inertia=0,1e300"][..],
            "--plant-set inertia[1]: inertia values must be at most 1e6 [kg m^2] in magnitude, got 1e300",
        ),
        (
            &["--r", "1e-300", "--controller", "hinf"][..],
            "--r: must be in [1e-12, 1e12] (the arm files' range of controller.r), got 1e-300",
        ),
        (&["--payload-com", "1,0,0"][..], "--payload-com: needs --payload-mass"),
        (
            &["--payload-mass", "1", "--payload-com", "1,1,0"][..],
            "--payload-com: a planar arm's payload must lie along",
        ),
        (&["--payload-mass", "-1"][..], "--payload-mass: must be finite and > 0 [kg], got -1"),
        (
            &["--plant-friction", "mu=1,1"][..],
            "--plant-friction mu: unknown parameter; the friction parameters are sigma0",
        ),
        (&["--plant-friction", "fc=1"][..], "--plant-friction fc: must list 2 values (one per joint), got 1"),
    ] {
        let (ok, _, err) = hinfgen(&[&base[..], extra].concat());
        assert!(!ok && err.contains(want), "{extra:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
    }
}

#[test]
fn study_with_uncertainty_reports_the_sweep() {
    let (dir, path) = study_copy("paper_robustness.toml", "sweep", &|t| {
        t.replacen("horizon = 2.0", "horizon = 0.2", 1).replacen("tf = 1.0", "tf = 0.1", 1)
    });
    let path = std::path::PathBuf::from(path);
    let out = dir.join("out");
    let (ok, stdout, err) =
        hinfgen(&["study", &path.display().to_string(), "--out", &out.display().to_string(), "--samples", "8"]);
    assert!(ok, "{err}");
    assert!(stdout.contains("hinf_designed                 td: p95 max|e| ["), "{stdout}");
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("## Robustness: Monte Carlo over an uncertain plant"), "{report}");
    assert!(report.contains("8 samples (seed 2026)"), "{report}");
    assert!(report.contains("- **H∞ (9), r = 1e-6, T_d**: failed 0.0 %, saturated 0.0 %; worst sample #"), "{report}");
    assert!(report.contains("| H∞ (9), r = 1e-6 | T_d | 2 |"), "{report}");
    assert!(report.contains("[robustness_max_e](figures/robustness_max_e.svg)"), "{report}");
    assert!(out.join("figures/robustness_max_e.svg").exists() && out.join("figures/robustness_max_e.png").exists());
    let (ok, _, err) =
        hinfgen(&["study", &path.display().to_string(), "--out", &out.display().to_string(), "--samples", "0"]);
    assert!(!ok && err.contains("uncertainty.samples: must be 1 to 1000000, got 0"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A copy of the paper study cut to 0.2 s, in its own temporary folder; returns (folder, file).
fn short_study(tag: &str, edit: &dyn Fn(String) -> String) -> (std::path::PathBuf, String) {
    study_copy("paper.toml", tag, &|t| {
        edit(t.replacen("horizon = 2.0", "horizon = 0.2", 1).replacen("tf = 1.0", "tf = 0.1", 1))
    })
}

/// design/studies/`file`, edited, in a temporary folder of its own beside every notes file of
/// design/studies (a study names its notes file beside it); returns (folder, study file).
fn study_copy(file: &str, tag: &str, edit: &dyn Fn(String) -> String) -> (std::path::PathBuf, String) {
    let studies = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("design/studies");
    let text = edit(std::fs::read_to_string(studies.join(file)).unwrap());
    let dir = std::env::temp_dir().join(format!("hinfgen-cli-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("study.toml");
    std::fs::write(&path, text).unwrap();
    for entry in std::fs::read_dir(&studies).unwrap() {
        let name = entry.unwrap().file_name().to_string_lossy().into_owned();
        if name.ends_with(".notes.md") {
            std::fs::copy(studies.join(&name), dir.join(&name)).unwrap();
        }
    }
    (dir, path.display().to_string())
}

fn leftovers(dir: &std::path::Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(".staging-") || n.contains(".old-"))
        .collect()
}

#[test]
fn study_output_names_are_checked_before_anything_is_written() {
    for (tag, from, to, want) in [
        (
            "slash",
            "name = \"ctc\"",
            "name = \"../ctc\"",
            "controllers[0].name: \"../ctc\" must be 1 to 64 ASCII letters",
        ),
        ("space", "name = \"td\"", "name = \"t d\"", "cases[1].name: \"t d\" must be 1 to 64 ASCII letters"),
        ("twice", "name = \"hinf\"", "name = \"ctc\"", "controllers[1].name: \"ctc\" is used twice"),
    ] {
        let (dir, path) = short_study(tag, &|t| t.replacen(from, to, 1));
        let out = dir.join("out");
        let (ok, _, err) = hinfgen(&["study", &path, "--out", &out.display().to_string(), "--no-battery"]);
        assert!(!ok && err.contains(want), "{tag}: {err}");
        assert!(!out.exists());
        std::fs::remove_dir_all(&dir).unwrap();
    }
    let (dir, path) = short_study("out", &|t| t);
    for (out, want) in [
        ("design/ir", "--out design/ir: is inside the source folder design/"),
        ("src/../generated", "--out src/../generated: is inside the source folder generated/"),
        (".", "--out .: is the working directory"),
        ("Cargo.toml", "--out Cargo.toml: exists and is not a folder"),
        ("tests/snapshots/../..", "--out tests/snapshots/../..: is the working directory"),
    ] {
        let (ok, _, err) = hinfgen(&["study", &path, "--out", out, "--no-battery"]);
        assert!(!ok && err.contains(want), "{out}: {err}");
    }
    let foreign = dir.join("photos");
    std::fs::create_dir_all(&foreign).unwrap();
    std::fs::write(foreign.join("cat.jpg"), "x").unwrap();
    let (ok, _, err) = hinfgen(&["study", &path, "--out", &foreign.display().to_string(), "--no-battery"]);
    assert!(!ok && err.contains("holds files but no report.md"), "{err}");
    assert!(foreign.join("cat.jpg").exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_study_replaces_its_report_folder_as_a_whole() {
    let (dir, path) = short_study("replace", &|t| t);
    let out = dir.join("report");
    let run = || hinfgen(&["study", &path, "--out", &out.display().to_string(), "--no-battery"]);
    let (ok, _, err) = run();
    assert!(ok, "{err}");
    std::fs::write(out.join("csv/stale.csv"), "from an older run").unwrap();
    let (ok, _, err) = run();
    assert!(ok, "{err}");
    assert!(out.join("report.md").is_file() && out.join("csv/ctc_td.csv").is_file());
    assert!(!out.join("csv/stale.csv").exists(), "the old folder was merged, not replaced");
    assert!(leftovers(&dir).is_empty(), "{:?}", leftovers(&dir));
    // A folder that cannot be created: one line, nothing left behind.
    std::fs::write(dir.join("file"), "").unwrap();
    let blocked = dir.join("file/report");
    let (ok, _, err) = hinfgen(&["study", &path, "--out", &blocked.display().to_string(), "--no-battery"]);
    assert!(!ok && err.lines().count() == 1 && err.contains("cannot create"), "{err}");
    assert!(leftovers(&dir).is_empty(), "{:?}", leftovers(&dir));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_interrupted_study_exits_130_and_writes_nothing() {
    // The robustness study with many samples runs for long enough to be interrupted.
    let (dir, path) = study_copy("paper_robustness.toml", "interrupt", &|t| t);
    let path = std::path::PathBuf::from(path);
    let out = dir.join("out");
    let mut child = Command::new(env!("CARGO_BIN_EXE_hinfgen"))
        .args(["study", &path.display().to_string(), "--out", &out.display().to_string(), "--samples", "100000"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    let status = Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap();
    assert!(status.success());
    let out_status = child.wait().unwrap();
    assert_eq!(out_status.code(), Some(130), "{out_status:?}");
    assert!(!out.exists());
    assert!(leftovers(&dir).is_empty(), "{:?}", leftovers(&dir));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_run_too_long_to_record_is_refused_before_it_allocates() {
    let (ok, _, err) = hinfgen(&["run", "--arm", "paper_2link", "--step", "1e-9", "--horizon", "100"]);
    assert!(!ok && err.contains("--step, --horizon: horizon 100 s at step 1e-9 s records 1.000e11 samples"), "{err}");
    let (dir, path) = short_study("steps", &|t| t.replacen("step = 1e-4", "step = 1e-10", 1));
    let (ok, _, err) = hinfgen(&["study", &path, "--out", &dir.join("o").display().to_string(), "--no-battery"]);
    assert!(!ok && err.contains(": step: horizon 0.2 s at step 1e-10 s records"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_full_disk_fails_the_study_in_one_line_and_leaves_nothing() {
    // A 64 KiB tmpfs holds none of a report's figures. Mounting needs root; elsewhere the test
    // has nothing to check and returns.
    let (dir, path) = short_study("full", &|t| t);
    let disk = dir.join("disk");
    std::fs::create_dir_all(&disk).unwrap();
    let mounted = Command::new("mount")
        .args(["-t", "tmpfs", "-o", "size=64k", "tmpfs", &disk.display().to_string()])
        .output()
        .is_ok_and(|o| o.status.success());
    if mounted {
        let out = disk.join("report");
        let (ok, _, err) = hinfgen(&["study", &path, "--out", &out.display().to_string(), "--no-battery"]);
        let left: Vec<_> = std::fs::read_dir(&disk).unwrap().map(|e| e.unwrap().file_name()).collect();
        let _ = Command::new("umount").arg(&disk).status();
        assert!(!ok && err.lines().count() == 1 && err.contains("No space left on device"), "{err}");
        assert!(left.is_empty(), "{left:?}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_failed_report_leaves_no_new_folder() {
    let dir = std::env::temp_dir().join(format!("hinfgen-cli-{}-newfolder", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/design/studies/paper.toml")).unwrap();
    assert!(text.contains("notes = \"paper.notes.md\""));
    std::fs::write(dir.join("x.toml"), text.replacen("notes = \"paper.notes.md\"", "notes = \"x.notes.md\"", 1))
        .unwrap();
    std::fs::write(dir.join("x.notes.md"), "bad: {{ctc.td.max_e3}}\n").unwrap();
    let out = dir.join("new").join("deeper").join("report");
    let study = dir.join("x.toml").display().to_string();
    let (ok, _, err) = hinfgen(&["study", &study, "--out", &out.display().to_string(), "--no-battery"]);
    assert!(!ok && err.contains("unknown placeholder `ctc.td.max_e3`"), "{err}");
    assert_eq!(err.lines().filter(|l| l.starts_with("error: ")).count(), 1, "{err}");
    assert!(!dir.join("new").exists(), "a failed study left the folders it created for --out");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn run_refuses_a_horizon_before_the_trajectory_ends() {
    let (ok, out, err) = hinfgen(&["run", "--arm", "paper_2link", "--horizon", "0.5"]);
    assert!(!ok && out.is_empty());
    assert!(err.contains("error: --horizon: must be >= the trajectory's end t = 1 s, got 0.5 s"), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
}

#[test]
fn run_saturates_at_the_studys_effort_limits() {
    let (dir, path) = study_copy("paper.toml", "effort", &|t| {
        t.replacen("integrator = \"rk4\"", "integrator = \"rk4\"\neffort = [3000.0, 2000.0]", 1)
    });
    let (ok, out, err) = hinfgen(&["run", "--arm", "paper_2link", "--controller", "ctc", "--study", &path]);
    assert!(ok, "{err}");
    assert!(out.contains("peak|tau| [3.000000e3, 2.000000e3]"), "{out}");
    let (ok, out, err) = hinfgen(&["run", "--arm", "paper_2link", "--controller", "ctc"]);
    assert!(ok && !out.contains("peak|tau| [3.000000e3, 2.000000e3]"), "{err}{out}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The paper arm's IR in a folder of its own, edited: (folder, path of the IR file).
fn ir_copy(tag: &str, edit: &dyn Fn(serde_json::Value) -> serde_json::Value) -> (std::path::PathBuf, String) {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(root.join("design/ir/paper_2link.json")).unwrap()).unwrap();
    let dir = std::env::temp_dir().join(format!("hinfgen-ir-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("paper_2link.json"), serde_json::to_string(&edit(doc)).unwrap()).unwrap();
    let shown = dir.display().to_string();
    (dir, shown)
}

fn final_q(out: &str) -> String {
    out.lines().find(|l| l.starts_with("final q:")).expect("--repeat prints the final q").to_owned()
}

/// The laws run with the design in the IR, not the one compiled in: new gains in the IR change
/// the run without a rebuild, and the run states the IR's r and γ*.
#[test]
fn the_design_is_read_from_the_ir_at_run_time() {
    let run = |ir: &str| {
        let (ok, out, err) = hinfgen(&[
            "--ir",
            ir,
            "run",
            "--arm",
            "paper_2link",
            "--controller",
            "hinf",
            "--horizon",
            "1",
            "--repeat",
            "1",
        ]);
        assert!(ok, "{err}");
        out
    };
    let designed = run("design/ir");
    let (same_dir, same) = ir_copy("same", &|d| d);
    assert_eq!(final_q(&run(&same)), final_q(&designed), "a copy of the IR runs the same design");
    let (dir, stiffer) = ir_copy("stiffer", &|mut d| {
        d["constants"]["kp"] = serde_json::json!([[400.0, 0.0], [0.0, 400.0]]);
        d["constants"]["kv"] = serde_json::json!([[40.0, 0.0], [0.0, 40.0]]);
        d["constants"]["r"] = serde_json::json!(0.5);
        d
    });
    let out = run(&stiffer);
    assert_ne!(final_q(&out), final_q(&designed), "the IR's gains reach the laws");
    assert!(out.contains("law H∞, r = 5e-1"), "{out}");
    for d in [dir, same_dir] {
        std::fs::remove_dir_all(d).unwrap();
    }
}

/// An IR whose model is not the compiled one is refused with one line saying how to rebuild; so
/// are a missing IR and an IR folder holding an interrupted commit.
#[test]
fn a_stale_missing_or_interrupted_ir_is_refused() {
    let (dir, stale) = ir_copy("stale", &|mut d| {
        d["model_hash"] = serde_json::json!("0".repeat(64));
        d
    });
    for args in [
        vec!["--ir", stale.as_str(), "run", "--arm", "paper_2link", "--horizon", "0.1"],
        vec!["--ir", stale.as_str(), "eval", "--arm", "paper_2link", "--q", "0,0"],
        vec!["--ir", stale.as_str(), "study", "design/studies/paper.toml", "--out", "/nonexistent/never-written"],
    ] {
        let (ok, _, err) = hinfgen(&args);
        assert!(!ok, "{args:?}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(
            err.contains(
                "paper_2link.json: the arm's model (hash 0000000000000000) is not the one this hinfgen was built from"
            ) && err.trim_end().ends_with("run `make build` to compile the new model"),
            "{err}"
        );
    }
    std::fs::create_dir(dir.join(".commit")).unwrap();
    let (ok, _, err) = hinfgen(&["--ir", &stale, "run", "--arm", "paper_2link", "--horizon", "0.1"]);
    assert!(!ok && err.contains("holds an interrupted commit (.commit/); run `make design` to complete it"), "{err}");
    let (ok, _, err) = hinfgen(&["--ir", "/nonexistent-ir", "run", "--arm", "paper_2link", "--horizon", "0.1"]);
    assert!(!ok && err.contains("/nonexistent-ir/paper_2link.json: cannot read the arm's IR"), "{err}");
    std::fs::remove_dir_all(dir).unwrap();
}

fn ur5_study(name: &str, edits: &[(&str, &str)]) -> String {
    let mut text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/design/studies/ur5.toml")).unwrap();
    for (from, to) in edits {
        assert!(text.contains(from), "{from}");
        text = text.replacen(from, to, 1);
    }
    let path = std::env::temp_dir().join(format!("hinfgen-cli-{}-{name}.toml", std::process::id()));
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

#[test]
fn eval_refuses_a_state_outside_the_joint_ranges() {
    let (ok, _, err) = hinfgen(&["eval", "--arm", "panda", "--q", "0,0,0,0,0,0,0"]);
    assert!(!ok);
    assert!(err.contains("--q: q = 0 is outside joint 4 (panda_joint4)'s range [-3.0718, -0.0698]"), "{err}");
    let (ok, _, err) = hinfgen(&["eval", "--arm", "panda", "--q", "0,0,0,-1,0,1,0"]);
    assert!(ok, "{err}");
    let (ok, _, err) = hinfgen(&["eval", "--arm", "ur5", "--q", "0,0,0,0,0,0", "--qd", "0,-3.5,0,0,0,0"]);
    assert!(!ok);
    assert!(err.contains("--qd: qd = -3.5 is over joint 2 (shoulder_lift_joint)'s velocity limit 3.15"), "{err}");
}

#[test]
fn a_reference_over_the_velocity_limits_names_the_joint_and_its_limit() {
    let path = ur5_study("too_fast", &[("horizon = 3.0", "horizon = 0.2"), ("tf = 2.0", "tf = 0.1")]);
    let (ok, _, err) = hinfgen(&["study", &path, "--out", &format!("{path}.out"), "--no-battery"]);
    assert!(!ok);
    assert!(err.contains("trajectory: joint 1 (shoulder_pan_joint) moves at"), "{err}");
    assert!(err.contains("over its velocity limit 3.15 rad/s; give the move more time"), "{err}");
}

#[test]
fn run_without_a_study_starts_inside_the_joint_ranges() {
    let (ok, out, err) = hinfgen(&["run", "--arm", "panda", "--horizon", "1"]);
    assert!(ok, "{err}");
    assert!(out.contains("time outside the position range [%]: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]"), "{out}");
    assert!(out.contains("hard stops off"), "{out}");
    let (ok, out, err) = hinfgen(&["run", "--arm", "panda", "--horizon", "1", "--hard-stops"]);
    assert!(ok && out.contains("hard stops on"), "{err}{out}");
}

#[test]
fn a_reference_outside_the_joint_ranges_names_the_joint_and_its_range() {
    let path = ur5_study("leaves", &[("qf_deg = [60.0, -45.0", "qf_deg = [60.0, -400.0")]);
    let (ok, _, err) = hinfgen(&["run", "--arm", "ur5", "--study", &path, "--horizon", "0.1", "--step", "5e-4"]);
    assert!(!ok);
    assert!(err.contains("trajectory.qf_deg: joint 2 (shoulder_lift_joint) reaches -400"), "{err}");
    assert!(err.contains("outside its range [-360"), "{err}");
    let (ok, _, err) = hinfgen(&["study", &path, "--out", &format!("{path}.out"), "--no-battery"]);
    assert!(!ok && err.contains("trajectory.qf_deg: joint 2 (shoulder_lift_joint)"), "{err}");
}

#[test]
fn the_study_report_shows_the_time_outside_the_joint_limits() {
    let path = ur5_study("limits", &[("horizon = 3.0", "horizon = 2.0\nhard_stops = true")]);
    let out = format!("{path}.out");
    let (ok, _, err) = hinfgen(&["study", &path, "--out", &out, "--no-battery", "--no-uncertainty"]);
    assert!(ok, "{err}");
    let report = std::fs::read_to_string(std::path::Path::new(&out).join("report.md")).unwrap();
    assert!(report.contains("Joint limits"), "no joint-limits section");
    assert!(report.contains("models the position limits as hard stops"), "hard stops not stated");
    assert!(report.contains("0.0 % / 0.0 %"), "no shares in the table");
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn a_plant_armature_the_model_lacks_makes_a_tracking_error() {
    let base = ["run", "--arm", "paper_2link", "--controller", "ctc", "--td", "0,0", "--horizon", "1"];
    let (ok, out, err) = hinfgen(&base);
    assert!(ok, "{err}");
    let max_e = |out: &str| -> Vec<f64> {
        let list = out.split("max|e| [").nth(1).and_then(|r| r.split(']').next()).unwrap_or_default().to_owned();
        list.split(", ").map(|x| x.parse().unwrap()).collect()
    };
    assert!(max_e(&out).iter().all(|e| *e < 1e-12), "{out}"); // the model: round-off only
    let (ok, out, err) = hinfgen(&[&base[..], &["--plant-set", "armature=50,50"]].concat());
    assert!(ok, "{err}");
    assert!(max_e(&out).iter().all(|e| *e > 1e-3), "{out}");
    let (ok, _, err) = hinfgen(&[&base[..], &["--plant-set", "armature=-1,0"]].concat());
    assert!(!ok && err.contains("--plant-set armature[0]: an armature must be >= 0"), "{err}");
}

/// The robustness study, short (0.2 s, 4 samples, a search of 12 simulations per pair), in a
/// folder of its own; `edit` changes its text further.
fn short_robustness(tag: &str, edit: &dyn Fn(String) -> String) -> (std::path::PathBuf, String) {
    study_copy("paper_robustness.toml", tag, &|t| {
        edit(
            t.replacen("horizon = 2.0", "horizon = 0.2", 1)
                .replacen("tf = 1.0", "tf = 0.1", 1)
                .replacen("samples = 1000", "samples = 4", 1)
                .replacen("budget = 120 }", "budget = 12 }", 1),
        )
    })
}

/// A row of the worst-case table of a report: (Monte Carlo max, its sample, the worst found).
fn worst_row(report: &str, controller: &str, case: &str) -> (f64, usize, f64) {
    let at = report.find("## Robustness: the worst plant in the box").expect("the worst-case section");
    let row = report[at..]
        .lines()
        .find(|l| l.starts_with(&format!("| {controller} | {case} |")))
        .unwrap_or_else(|| panic!("no row {controller} / {case}"));
    let cells: Vec<&str> = row.split('|').map(str::trim).collect();
    (cells[3].parse().unwrap(), cells[4].trim_start_matches('#').parse().unwrap(), cells[5].parse().unwrap())
}

/// The peak of the `max|e| [...]` list of the line after `head` in `hinfgen run`'s output.
fn peak_after(out: &str, head: &str) -> f64 {
    let line =
        out.lines().skip_while(|l| !l.starts_with(head)).nth(1).unwrap_or_else(|| panic!("no {head:?} in {out}"));
    let list = line.split("max|e| [").nth(1).and_then(|r| r.split(']').next()).unwrap();
    list.split(", ").map(|x| x.parse::<f64>().unwrap()).fold(0.0, f64::max)
}

#[test]
fn run_sample_and_worst_run_again_what_the_study_found() {
    let (dir, path) = short_robustness("rerun", &|t| t);
    let out = dir.join("report");
    let (ok, _, err) = hinfgen(&["study", &path, "--out", out.to_str().unwrap(), "--no-battery"]);
    assert!(ok, "{err}");
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    let (mc, k, found) = worst_row(&report, "computed torque (7)", "T_d");
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-3 * b;
    let sample = format!("{k}");
    let (ok, text, err) = hinfgen(&["run", "--arm", "paper_2link", "--study", &path, "--sample", &sample]);
    assert!(ok, "{err}");
    assert!(close(peak_after(&text, &format!("ctc/td on --sample {k}: payload.mass × ")), mc), "{text}\n{mc}");
    let written = dir.join("worst");
    let (ok, text, err) =
        hinfgen(&["run", "--arm", "paper_2link", "--study", &path, "--worst", "--out", written.to_str().unwrap()]);
    assert!(ok, "{err}");
    assert!(close(peak_after(&text, "ctc/td on --worst: payload.mass × "), found), "{text}\n{found}");
    assert!(written.join("csv/ctc_payload_td.csv").exists() && written.join("figures/fig3_ctc_e_joint1.svg").exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn run_sample_and_worst_errors_are_one_line() {
    let (dir, path) = short_robustness("rerun-errors", &|t| t.replacen("worst_case = {", "# worst_case = {", 1));
    let run = |extra: &[&str]| {
        let (ok, _, err) = hinfgen(&[&["run", "--arm", "paper_2link", "--study", &path][..], extra].concat());
        assert!(!ok && err.lines().count() == 1, "{err}");
        err
    };
    let e = run(&["--sample", "4"]);
    assert!(e.ends_with("uncertainty.samples: sample 4 is out of range: the sweep has 4 samples, 0 to 3\n"), "{e}");
    assert!(e.starts_with("error: --sample 4: "), "{e}");
    let e = run(&["--worst"]);
    assert!(e.contains("--worst: ") && e.contains("uncertainty.worst_case: the table has no worst_case search"), "{e}");
    let e = run(&["--sample", "1", "--worst"]);
    assert!(e.contains("--sample, --worst: give one of them"), "{e}");
    let (ok, _, e) = hinfgen(&["run", "--arm", "paper_2link", "--sample", "1"]);
    assert!(!ok && e.contains("--sample 1: needs --study, a study file with an [uncertainty] table"), "{e}");
    let (ok, _, e) = hinfgen(&["run", "--arm", "paper_2link", "--study", "design/studies/paper.toml", "--worst"]);
    assert!(!ok && e.contains("uncertainty: the study has no [uncertainty] table: there is no sweep to re-run"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}
