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
        "0.2",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    assert!(out.contains("paper_2link lugre: max|e|"), "{out}");
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.starts_with("t,q1,q2,q_ref1"));
    assert_eq!(text.lines().count(), 2002);
}

#[test]
fn unknown_arm() {
    let (ok, _, err) = hinfgen(&["run", "--arm", "nope"]);
    assert!(!ok);
    assert!(
        err.contains(
            "error: --arm: unknown arm \"nope\"; generated arms are panda, paper_2link, planar_3link, planar_4link, planar_6link, ur5"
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
            "law",
            "law = \"ctc\"",
            "law = \"pid\"",
            "line 30: unknown variant `pid`, expected `ctc` or `hinf` (in `law = \"pid\"`)",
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
    let (ok, _, err) = hinfgen(&["run", "--arm", "paper_2link", "--horizon", "0.1", "--study", &broken]);
    assert!(!ok);
    assert!(err.contains(&format!("error: {broken}: line ")), "{err}");
    let (ok, _, err) =
        hinfgen(&["run", "--arm", "planar_3link", "--horizon", "0.1", "--study", "design/studies/paper.toml"]);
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
        let mut args = vec!["run", "--arm", "paper_2link", "--controller", "ctc", "--horizon", "0.5"];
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
    let (ok, out, err) = hinfgen(&["run", "--arm", "paper_2link", "--controller", "ctc", "--horizon", "0.2"]);
    assert!(ok, "{err}");
    assert!(out.contains("arm paper_2link (2 joints), law computed torque, certified γ* = "), "{out}");
    assert!(out.contains("study design/studies/paper.toml; T_d = [-10.0, 20.0] N m; friction none"), "{out}");
    assert!(out.contains("attenuation ‖z‖₂/‖w‖₂ = "), "{out}");
    // Small values keep their digits (computed torque without disturbance tracks to round-off).
    let (ok, out, _) =
        hinfgen(&["run", "--arm", "paper_2link", "--controller", "ctc", "--horizon", "0.2", "--td", "0,0"]);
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
        .args(["run", "--arm", "paper_2link", "--horizon", "0.1"])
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
