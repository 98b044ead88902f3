//! codegen writes the generated crate as one set: a kill after any rename, a rename failing
//! with EIO or a full disk while staging leaves the old crate or, after the next run, the new
//! one, with no stray files; design/ir's interrupted commits are completed before it is read.
//! The protocol itself (docs/commit-protocol.md) is checked case by case against the table both
//! languages run, docs/commit-protocol-cases.toml.

mod common;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use hinfgen_codegen::commit;

/// A fresh scratch directory under target/ for one test.
fn scratch(name: &str) -> PathBuf {
    let dir = common::root().join("target/test-commit").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Every file under `dir` (hidden ones too), by path relative to `dir`.
fn contents(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    fn walk(base: &Path, dir: &Path, out: &mut BTreeMap<String, Vec<u8>>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                walk(base, &path, out);
            } else {
                let rel = path.strip_prefix(base).unwrap().to_string_lossy().into_owned();
                out.insert(rel, std::fs::read(&path).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

fn copy_dir(from: &Path, to: &Path) {
    let _ = std::fs::remove_dir_all(to);
    for (rel, bytes) in contents(from) {
        let path = to.join(rel);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, bytes).unwrap();
    }
}

fn codegen(ir: &Path, out: &Path, fault: Option<&str>, check: bool) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_hinfgen-codegen"));
    cmd.arg("--ir").arg(ir).arg("--out").arg(out);
    if check {
        cmd.arg("--check");
    }
    cmd.env_remove(commit::FAULT_ENV);
    if let Some(f) = fault {
        cmd.env(commit::FAULT_ENV, f);
    }
    cmd.output().unwrap()
}

/// An IR directory of the given shipped arms.
fn ir_dir(dir: &Path, arms: &[&str]) -> PathBuf {
    std::fs::create_dir_all(dir).unwrap();
    for arm in arms {
        let file = format!("{arm}.json");
        std::fs::copy(common::root().join("design/ir").join(&file), dir.join(&file)).unwrap();
    }
    dir.to_owned()
}

/// The old crate (arms paper_2link and planar_3link), the IR of the new one (paper_2link and
/// planar_4link), and the new crate as an unfaulted run writes it.
struct Case {
    old: BTreeMap<String, Vec<u8>>,
    new: BTreeMap<String, Vec<u8>>,
    old_dir: PathBuf,
    new_ir: PathBuf,
}

impl Case {
    /// The files the switch renames (new or changed) and the ones it removes.
    fn changed(&self) -> usize {
        self.new.iter().filter(|(k, v)| self.old.get(*k) != Some(*v)).count()
    }
    fn removed(&self) -> usize {
        self.old.keys().filter(|k| !self.new.contains_key(*k)).count()
    }
}

/// The crate's build script (build.rs, as rendered), compiled once: what `cargo build` runs
/// before it compiles any of the crate's modules.
fn build_script(dir: &Path) -> PathBuf {
    let exe = dir.join("build-script");
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".to_owned());
    let res = Command::new(rustc)
        .args(["--edition", "2024", "-O", "-o"])
        .arg(&exe)
        .arg(dir.join("new/build.rs"))
        .output()
        .unwrap();
    assert!(res.status.success(), "{}", String::from_utf8_lossy(&res.stderr));
    exe
}

/// The build script's verdict on the crate in `out`: `None` if it would build, else its error.
fn reader(script: &Path, out: &Path) -> Option<String> {
    let res = Command::new(script).env("CARGO_MANIFEST_DIR", out).output().unwrap();
    let stdout = String::from_utf8_lossy(&res.stdout).into_owned();
    let error = stdout.lines().find_map(|l| l.strip_prefix("cargo::error=")).map(str::to_owned);
    assert_eq!(res.status.success(), error.is_none(), "{stdout}");
    error
}

fn case(name: &str) -> Case {
    let base = scratch(name);
    // One IR directory, as design/ir: its banner path is the same in both crates.
    let ir = ir_dir(&base.join("ir"), &["paper_2link", "planar_3link"]);
    let (old_dir, new_dir) = (base.join("old"), base.join("new"));
    assert!(codegen(&ir, &old_dir, None, false).status.success());
    std::fs::remove_file(ir.join("planar_3link.json")).unwrap();
    let new_ir = ir_dir(&ir, &["planar_4link"]);
    assert!(codegen(&new_ir, &new_dir, None, false).status.success());
    Case { old: contents(&old_dir), new: contents(&new_dir), old_dir, new_ir }
}

#[test]
fn a_kill_after_each_rename_is_completed_by_the_next_run() {
    let c = case("kill");
    let script = build_script(c.old_dir.parent().unwrap());
    // Cargo.toml, SHA256SUMS, arms/planar_4link/{Cargo.toml, src/lanes.rs, src/lib.rs,
    // src/single.rs} (new) and src/lib.rs are renamed in that order, arms/planar_3link/'s four
    // files are removed;
    // base/ and arms/paper_2link/ are unchanged and not rewritten.
    let (changed, removed) = (c.changed(), c.removed());
    assert_eq!((changed, removed), (7, 4));
    for k in 0..=changed + removed {
        let out = c.old_dir.with_file_name(format!("kill{k}"));
        copy_dir(&c.old_dir, &out);
        let res = codegen(&c.new_ir, &out, Some(&format!("kill:{k}")), false);
        assert!(res.status.code().is_none(), "kill:{k}: the writer must die by a signal: {res:?}");
        assert!(commit::pending(&out), "kill:{k}: the journal stays");
        // What a reader sees in between: --check names the interrupted commit and the stamp
        // tells the set is not whole (except when nothing or everything had moved).
        let check = codegen(&c.new_ir, &out, None, true);
        assert!(!check.status.success());
        assert!(String::from_utf8_lossy(&check.stderr).contains("holds an interrupted commit"), "kill:{k}");
        let mixed = commit::stamp_problems(&out, "SHA256SUMS");
        assert_eq!(mixed.is_empty(), k == 0 || k >= changed, "kill:{k}: {mixed:?}");
        // cargo build refuses it: its build script finds the journal.
        let refused = reader(&script, &out).unwrap_or_else(|| panic!("kill:{k}: the build script let it build"));
        assert!(refused.contains("a commit of the generated files was interrupted (.commit/ is present)"), "{refused}");
        // The next run completes the new set; nothing else is left.
        assert!(codegen(&c.new_ir, &out, None, false).status.success());
        assert_eq!(contents(&out), c.new, "kill:{k}");
        assert!(codegen(&c.new_ir, &out, None, true).status.success(), "kill:{k}: fresh after recovery");
        assert_eq!(reader(&script, &out), None, "kill:{k}: builds after recovery");
    }
}

#[test]
fn a_rename_failing_with_eio_is_one_line_and_completed_by_the_next_run() {
    let c = case("eio");
    let script = build_script(c.old_dir.parent().unwrap());
    for k in 1..=c.changed() + c.removed() {
        let out = c.old_dir.with_file_name(format!("eio{k}"));
        copy_dir(&c.old_dir, &out);
        let res = codegen(&c.new_ir, &out, Some(&format!("eio:{k}")), false);
        assert_eq!(res.status.code(), Some(1), "eio:{k}");
        let err = String::from_utf8_lossy(&res.stderr).into_owned();
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.starts_with("error: ") && err.contains("Input/output error"), "{err}");
        assert!(err.contains("the next run completes them"), "{err}");
        let refused = reader(&script, &out).unwrap_or_else(|| panic!("eio:{k}: the build script let it build"));
        assert!(refused.contains("(.commit/ is present)"), "{refused}");
        assert!(codegen(&c.new_ir, &out, None, false).status.success());
        assert_eq!(contents(&out), c.new, "eio:{k}");
        assert_eq!(reader(&script, &out), None, "eio:{k}: builds after recovery");
    }
}

#[test]
fn a_full_disk_while_staging_leaves_the_old_crate() {
    let c = case("enospc");
    for k in 1..=c.changed() {
        let out = c.old_dir.with_file_name(format!("enospc{k}"));
        copy_dir(&c.old_dir, &out);
        let res = codegen(&c.new_ir, &out, Some(&format!("enospc:{k}")), false);
        assert_eq!(res.status.code(), Some(1), "enospc:{k}");
        let err = String::from_utf8_lossy(&res.stderr).into_owned();
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains("No space left on device") && err.contains("nothing was changed"), "{err}");
        assert_eq!(contents(&out), c.old, "enospc:{k}: the old crate, no staging");
    }
}

#[test]
fn a_failed_commit_into_a_new_folder_leaves_no_folder() {
    let c = case("newfolder");
    let top = c.old_dir.with_file_name("new_folder");
    let _ = std::fs::remove_dir_all(&top);
    let out = top.join("deeper").join("generated");
    let res = codegen(&c.new_ir, &out, Some("enospc:1"), false);
    assert_eq!(res.status.code(), Some(1));
    let err = String::from_utf8_lossy(&res.stderr).into_owned();
    assert!(err.contains("No space left on device") && err.contains("nothing was changed"), "{err}");
    assert!(!top.exists(), "the folders the failed commit created are gone");
    assert!(codegen(&c.new_ir, &out, None, false).status.success());
    assert_eq!(contents(&out), c.new);
}

#[test]
fn a_malformed_fault_hook_is_refused() {
    let c = case("badhook");
    let res = codegen(&c.new_ir, &c.old_dir, Some("eio:0"), false);
    assert_eq!(res.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&res.stderr).contains("HINFGEN_COMMIT_FAULT=\"eio:0\""));
    assert_eq!(contents(&c.old_dir), c.old);
}

#[test]
fn the_build_script_refuses_a_file_that_is_not_the_stamped_one() {
    let c = case("buildstamp");
    let script = build_script(c.old_dir.parent().unwrap());
    assert_eq!(reader(&script, &c.old_dir), None);
    let lib = c.old_dir.join("src/lib.rs");
    let text = std::fs::read_to_string(&lib).unwrap();
    std::fs::write(&lib, text.replace("pub use", "pub  use")).unwrap();
    let refused = reader(&script, &c.old_dir).expect("an edited module is refused");
    assert!(refused.ends_with("src/lib.rs: differs from the digest in SHA256SUMS (edited by hand, or from another set); run `make generate`"), "{refused}");
    std::fs::remove_file(&lib).unwrap();
    let refused = reader(&script, &c.old_dir).expect("a missing module is refused");
    assert!(refused.contains("src/lib.rs: listed in SHA256SUMS but cannot be read"), "{refused}");
}

/// The real `cargo build` of a standalone copy of a crate whose commit was killed: it stops at
/// the build script, before compiling any module, and builds once the next run completed it.
#[test]
fn cargo_build_refuses_an_interrupted_crate() {
    let c = case("cargo");
    let base = std::env::temp_dir().join(format!("hinfgen-commit-cargo-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&base);
    let out = base.join("crate");
    let standalone = |fault: Option<&str>| {
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_hinfgen-codegen"));
        cmd.arg("--ir").arg(&c.new_ir).arg("--out").arg(&out).arg("--standalone");
        cmd.env_remove(commit::FAULT_ENV);
        if let Some(f) = fault {
            cmd.env(commit::FAULT_ENV, f);
        }
        cmd.output().unwrap()
    };
    let first = c.new_ir.with_file_name("ir-first");
    ir_dir(&first, &["paper_2link"]);
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_hinfgen-codegen"));
    assert!(cmd.arg("--ir").arg(&first).arg("--out").arg(&out).arg("--standalone").output().unwrap().status.success());
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    let build = || {
        Command::new(&cargo)
            .args(["build", "--offline", "--quiet", "--manifest-path"])
            .arg(out.join("Cargo.toml"))
            .env("CARGO_TARGET_DIR", base.join("target"))
            .output()
            .unwrap()
    };
    assert!(build().status.success(), "the first set builds");
    // The set renames Cargo.toml, SHA256SUMS, the arm crates' files (paper_2link's banner names
    // another IR folder; planar_4link is new), base/ and src/lib.rs. Killed after 2 renames, the
    // facade's manifest names an arm crate that is not switched in yet: cargo itself refuses to
    // load the set. Killed after 9 (each arm crate has src/lanes.rs, src/lib.rs and src/single.rs),
    // every crate loads and the build scripts refuse.
    for (k, message) in
        [(2, "failed to read"), (9, "a commit of the generated files was interrupted (.commit/ is present)")]
    {
        assert!(standalone(Some(&format!("kill:{k}"))).status.code().is_none());
        let res = build();
        let err = String::from_utf8_lossy(&res.stderr).into_owned();
        assert!(!res.status.success(), "kill:{k}: {err}");
        assert!(err.contains(message), "kill:{k}: {err}");
        assert!(standalone(None).status.success());
        let res = build();
        assert!(res.status.success(), "kill:{k}: {}", String::from_utf8_lossy(&res.stderr));
        // Back to the first set for the next fault.
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_hinfgen-codegen"));
        assert!(
            cmd.arg("--ir").arg(&first).arg("--out").arg(&out).arg("--standalone").output().unwrap().status.success()
        );
    }
    std::fs::remove_dir_all(&base).unwrap();
}

#[test]
fn check_names_a_file_that_is_not_the_stamped_one() {
    let c = case("stamp");
    let lib = c.old_dir.join("src/lib.rs");
    let text = std::fs::read_to_string(&lib).unwrap();
    std::fs::write(&lib, text.replace("pub use", "pub  use")).unwrap();
    let res = codegen(&c.new_ir, &c.old_dir, None, true);
    assert!(!res.status.success());
    let err = String::from_utf8_lossy(&res.stderr).into_owned();
    assert!(err.contains(&format!("{} is not the file its generation stamp", lib.display())), "{err}");
}

/// design/commit.py's journal in the IR directory (killed after its commit point) is completed
/// by codegen under the same protocol before it reads the IR.
#[test]
fn an_interrupted_ir_commit_is_completed_before_the_ir_is_read() {
    let base = scratch("ir_recovery");
    let ir = ir_dir(&base.join("ir"), &["paper_2link"]);
    let staging = ir.join(commit::STAGING);
    std::fs::create_dir_all(&staging).unwrap();
    std::fs::copy(common::root().join("design/ir/planar_4link.json"), staging.join("1")).unwrap();
    std::fs::write(staging.join(commit::JOURNAL), r#"{"replace": [["1", "planar_4link.json"]], "remove": []}"#)
        .unwrap();
    let out = base.join("out");
    let check = codegen(&ir, &out, None, true);
    assert!(!check.status.success());
    assert!(String::from_utf8_lossy(&check.stderr).contains("holds an interrupted commit"));
    let res = codegen(&ir, &out, None, false);
    assert!(res.status.success(), "{res:?}");
    assert!(String::from_utf8_lossy(&res.stderr).contains("note: completed an interrupted commit"));
    assert!(!commit::pending(&ir));
    assert!(out.join("arms/planar_4link/src/lib.rs").is_file());
    // A staging that never reached its commit point is dropped: the IR stays as it was.
    std::fs::create_dir_all(&staging).unwrap();
    std::fs::write(staging.join("1"), "half a file").unwrap();
    assert!(codegen(&ir, &out, None, false).status.success());
    assert!(!commit::pending(&ir));
    assert_eq!(contents(&ir).keys().collect::<Vec<_>>(), ["paper_2link.json", "planar_4link.json"]);
}

/// An arm whose IR does not match its generation stamp (a mixed set) is refused, naming the file.
#[test]
fn an_ir_set_that_is_not_whole_is_refused() {
    let base = scratch("ir_mixed");
    let ir = ir_dir(&base.join("ir"), &["paper_2link"]);
    std::fs::copy(common::root().join("design/ir/paper_2link.sha256"), ir.join("paper_2link.sha256")).unwrap();
    std::fs::copy(common::root().join("design/ir/paper_2link.report.md"), ir.join("paper_2link.report.md")).unwrap();
    std::fs::copy(common::root().join("design/ir/paper_2link.reference.json"), ir.join("paper_2link.reference.json"))
        .unwrap();
    let out = base.join("out");
    assert!(codegen(&ir, &out, None, false).status.success(), "the shipped set is whole");
    std::fs::write(ir.join("paper_2link.report.md"), "a report of another design\n").unwrap();
    let before = contents(&out);
    let res = codegen(&ir, &out, None, false);
    assert_eq!(res.status.code(), Some(1));
    let err = String::from_utf8_lossy(&res.stderr).into_owned();
    assert!(err.contains("the arm's IR set is not whole: "), "{err}");
    assert!(err.contains("paper_2link.report.md is not the file its generation stamp"), "{err}");
    assert_eq!(contents(&out), before);
}

/// Make a folder unwritable, for root too (the immutable attribute); false if that cannot be done.
fn read_only(dir: &Path, on: bool) -> bool {
    Command::new("chattr").arg(if on { "+i" } else { "-i" }).arg(dir).status().is_ok_and(|s| s.success())
}

/// A read-only crate folder and a real full disk (a 64 KiB tmpfs, where mounting is allowed):
/// one line, and the crate as it was.
#[test]
fn a_read_only_or_full_output_is_one_line_and_changes_nothing() {
    let c = case("readonly");
    let dirs = [c.old_dir.clone(), c.old_dir.join("src")];
    if dirs.iter().all(|d| read_only(d, true)) {
        let res = codegen(&c.new_ir, &c.old_dir, None, false);
        for d in &dirs {
            assert!(read_only(d, false));
        }
        assert_eq!(res.status.code(), Some(1));
        let err = String::from_utf8_lossy(&res.stderr).into_owned();
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains("Operation not permitted") && err.ends_with("nothing was changed\n"), "{err}");
        assert_eq!(contents(&c.old_dir), c.old);
    }
    let full = c.old_dir.with_file_name("full");
    std::fs::create_dir_all(&full).unwrap();
    let mounted = Command::new("mount")
        .args(["-t", "tmpfs", "-o", "size=64k", "tmpfs"])
        .arg(&full)
        .status()
        .is_ok_and(|s| s.success());
    if mounted {
        let res = codegen(&c.new_ir, &full.join("out"), None, false);
        let left = contents(&full);
        assert!(Command::new("umount").arg(&full).status().unwrap().success());
        assert_eq!(res.status.code(), Some(1));
        let err = String::from_utf8_lossy(&res.stderr).into_owned();
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains("No space left on device") && err.ends_with("nothing was changed\n"), "{err}");
        assert!(left.is_empty(), "{:?}", left.keys());
    }
}

// -- the protocol's conformance cases (docs/commit-protocol-cases.toml), which
// -- design/tests/test_commit.py runs against design/commit.py too.

#[derive(serde::Deserialize)]
struct Cases {
    set: CaseSet,
    case: Vec<ProtocolCase>,
    stamp: Vec<StampCase>,
    recover_unjournaled: Unjournaled,
}

#[derive(serde::Deserialize)]
struct CaseSet {
    old: BTreeMap<String, String>,
    new: BTreeMap<String, String>,
    remove: Vec<String>,
    steps: Vec<String>,
}

#[derive(serde::Deserialize)]
struct ProtocolCase {
    fault: String,
    outcome: String,
    #[serde(default)]
    moved: usize,
    #[serde(default)]
    message: String,
}

#[derive(serde::Deserialize)]
struct StampCase {
    files: BTreeMap<String, String>,
    text: String,
}

#[derive(serde::Deserialize)]
struct Unjournaled {
    staged: BTreeMap<String, String>,
}

fn cases() -> Cases {
    let text = std::fs::read_to_string(common::root().join("docs/commit-protocol-cases.toml")).unwrap();
    toml::from_str(&text).unwrap()
}

fn paths(files: &BTreeMap<String, String>) -> BTreeMap<PathBuf, String> {
    files.iter().map(|(k, v)| (PathBuf::from(k), v.clone())).collect()
}

fn text_contents(dir: &Path) -> BTreeMap<String, String> {
    contents(dir).into_iter().map(|(k, v)| (k, String::from_utf8(v).unwrap())).collect()
}

/// The environment variable that makes [`protocol_case_child`] the child of a case: the
/// directory it commits the case set's new files into.
const CHILD_ENV: &str = "HINFGEN_COMMIT_CASE_DIR";

/// Not a test of its own: the child process of [`protocol_cases`] (this test binary, run again
/// with only this test and `CHILD_ENV` set), which commits the new set under the case's fault.
#[test]
fn protocol_case_child() {
    let Ok(dir) = std::env::var(CHILD_ENV) else { return };
    let set = cases().set;
    let remove: Vec<PathBuf> = set.remove.iter().map(PathBuf::from).collect();
    match commit::commit(Path::new(&dir), &paths(&set.new), &remove) {
        Ok(_) => std::process::exit(0),
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(1)
        }
    }
}

#[test]
fn protocol_cases() {
    let all = cases();
    let set = &all.set;
    let mut fin: BTreeMap<String, String> =
        set.old.iter().filter(|(k, _)| !set.remove.contains(k)).map(|(k, v)| (k.clone(), v.clone())).collect();
    fin.extend(set.new.clone());
    for (i, case) in all.case.iter().enumerate() {
        let what = format!("case {i} ({:?})", case.fault);
        let out = scratch(&format!("protocol{i}"));
        commit::commit(&out, &paths(&set.old), &[]).unwrap();
        let res = Command::new(std::env::current_exe().unwrap())
            .args(["protocol_case_child", "--exact", "--nocapture", "--test-threads=1"])
            .env(CHILD_ENV, &out)
            .env(commit::FAULT_ENV, &case.fault)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&res.stderr).into_owned();
        match case.outcome.as_str() {
            "killed" => assert!(res.status.code().is_none(), "{what}: must die by a signal: {res:?}"),
            "done" => assert!(res.status.success(), "{what}: {err}"),
            _ => assert!(res.status.code() == Some(1) && err.contains(&case.message), "{what}: {err}"),
        }
        if matches!(case.outcome.as_str(), "killed" | "failed_after") {
            assert!(commit::pending(&out), "{what}: the journal stays");
            for (k, name) in set.steps.iter().enumerate() {
                let state = if k < case.moved { &fin } else { &set.old };
                let on_disk = std::fs::read_to_string(out.join(name)).ok();
                assert_eq!(on_disk.as_ref(), state.get(name), "{what}: {name}");
            }
            assert!(commit::recover(&out).unwrap(), "{what}: a recovery completes it");
        }
        let expected = if matches!(case.outcome.as_str(), "failed_before" | "refused") { &set.old } else { &fin };
        assert_eq!(&text_contents(&out), expected, "{what}");
        assert!(!commit::pending(&out), "{what}");
    }
}

#[test]
fn protocol_stamps() {
    for case in cases().stamp {
        assert_eq!(commit::stamp(&paths(&case.files)), case.text);
    }
}

#[test]
fn protocol_recovery_drops_an_unjournaled_staging() {
    let all = cases();
    let out = scratch("protocol_unjournaled");
    commit::commit(&out, &paths(&all.set.old), &[]).unwrap();
    std::fs::create_dir_all(out.join(commit::STAGING)).unwrap();
    for (name, text) in &all.recover_unjournaled.staged {
        std::fs::write(out.join(commit::STAGING).join(name), text).unwrap();
    }
    assert!(commit::recover(&out).unwrap());
    assert_eq!(text_contents(&out), all.set.old);
}
