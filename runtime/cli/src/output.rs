//! Output folders written as a whole or not at all.
//!
//! A study writes its report, figures and CSV into a staging folder beside `--out`, then
//! switches it in by renames: an existing report folder is renamed aside, the staging folder
//! takes its name, and the old folder is removed. A failure while writing (a full disk, a
//! bad name) leaves the old folder untouched and removes the staging folder. An interrupt
//! (Ctrl-C, SIGTERM) removes the staging folder and exits with status 130.

use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Folders of the source tree a study may not write into.
pub const SOURCE_FOLDERS: [&str; 14] = [
    "design",
    "src",
    "runtime",
    "generated",
    "codegen",
    "core",
    "check",
    "tests",
    "benches",
    "bench",
    "tools",
    "python",
    "docs",
    ".git",
];

/// The staging folders to remove if the process is interrupted.
static STAGING: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// Install the interrupt handler: remove the staging folders, then exit with 130. Call once.
pub fn on_interrupt_clean_up() -> Result<(), String> {
    ctrlc::set_handler(|| {
        if let Ok(dirs) = STAGING.lock() {
            for d in dirs.iter() {
                let _ = std::fs::remove_dir_all(d);
            }
        }
        eprintln!("interrupted: nothing written");
        std::process::exit(130);
    })
    .map_err(|e| format!("cannot install the interrupt handler: {e}"))
}

/// Check that `out` may receive a report: not a source folder of this tree (relative to the
/// working directory) and, if it exists, a folder that holds a report or nothing.
pub fn check_out(out: &Path) -> Result<(), String> {
    let shown = out.display();
    let cwd = std::env::current_dir().map_err(|e| format!("--out {shown}: no working directory: {e}"))?;
    let absolute = if out.is_absolute() { out.to_path_buf() } else { cwd.join(out) };
    let normal = normalise(&absolute);
    for src in SOURCE_FOLDERS {
        let dir = cwd.join(src);
        if dir.exists() && normal.starts_with(normalise(&dir)) {
            return Err(format!(
                "--out {shown}: is inside the source folder {src}/; write reports elsewhere (e.g. report/)"
            ));
        }
    }
    if normal == normalise(&cwd) {
        return Err(format!("--out {shown}: is the working directory; write reports into a folder of their own"));
    }
    if out.exists() {
        if !out.is_dir() {
            return Err(format!("--out {shown}: exists and is not a folder"));
        }
        let mut entries = std::fs::read_dir(out).map_err(|e| format!("--out {shown}: cannot read: {e}"))?;
        let empty = entries.next().is_none();
        if !empty && !out.join("report.md").is_file() {
            return Err(format!(
                "--out {shown}: holds files but no report.md, so it is not a report folder to replace; choose another folder"
            ));
        }
    }
    Ok(())
}

/// `..` and `.` resolved without touching the file system.
fn normalise(p: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            std::path::Component::ParentDir => {
                out.pop();
            }
            std::path::Component::CurDir => {}
            c => out.push(c),
        }
    }
    out
}

/// Write a folder through `write` into a staging folder beside `out`, then switch it in.
pub fn write_folder(out: &Path, write: impl FnOnce(&Path) -> Result<(), String>) -> Result<(), String> {
    check_out(out)?;
    let name = out.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| "report".to_owned());
    let parent = match out.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    // The folders created for `out`'s parent, innermost first: a failed write removes them again.
    let created: Vec<PathBuf> =
        parent.ancestors().take_while(|p| !p.as_os_str().is_empty() && !p.exists()).map(Path::to_owned).collect();
    let remove_created = || {
        for d in &created {
            let _ = std::fs::remove_dir(d);
        }
    };
    if let Err(e) = std::fs::create_dir_all(&parent) {
        remove_created();
        return Err(format!("{}: cannot create: {e}", parent.display()));
    }
    let pid = std::process::id();
    let staging = parent.join(format!(".{name}.staging-{pid}"));
    let old = parent.join(format!(".{name}.old-{pid}"));
    let _ = std::fs::remove_dir_all(&staging);
    if let Err(e) = std::fs::create_dir(&staging) {
        remove_created();
        return Err(format!("{}: cannot create: {e}", staging.display()));
    }
    if let Ok(mut v) = STAGING.lock() {
        v.push(staging.clone());
    }
    let finish = |result: Result<(), String>| {
        if let Ok(mut v) = STAGING.lock() {
            v.retain(|d| d != &staging);
        }
        if result.is_err() {
            let _ = std::fs::remove_dir_all(&staging);
            remove_created();
        }
        result
    };
    if let Err(e) = write(&staging) {
        return finish(Err(e));
    }
    let switched = (|| {
        if out.exists() {
            std::fs::rename(out, &old)
                .map_err(|e| format!("{}: cannot move the old report aside: {e}", out.display()))?;
        }
        if let Err(e) = std::fs::rename(&staging, out) {
            let _ = std::fs::rename(&old, out);
            return Err(format!("{}: cannot switch the new report in: {e}", out.display()));
        }
        Ok(())
    })();
    let result = finish(switched);
    let _ = std::fs::remove_dir_all(&old);
    result
}
