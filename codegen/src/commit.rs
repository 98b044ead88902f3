//! Multi-file commits that leave either the old set of files or the new one, for generated/ (and
//! for design/ir, whose interrupted commits codegen completes before it reads the IR).
//!
//! Under an exclusive lock (flock) on the output directory: an earlier run's `.commit/` is rolled
//! forward if its `JOURNAL` exists and removed otherwise; the new files are staged, the journal
//! is written (the commit point), and the staged files are switched into place. The protocol, its
//! fault hook `HINFGEN_COMMIT_FAULT` and its errors are specified in docs/commit-protocol.md;
//! design/commit.py implements it for the IR, and both implementations run the cases of
//! docs/commit-protocol-cases.toml. The generation stamp `SHA256SUMS` is part of the set, so that
//! `--check` can tell a set on disk that is not whole.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

/// The staging directory inside the output directory.
pub const STAGING: &str = ".commit";
/// The journal whose presence marks a commit past its commit point.
pub const JOURNAL: &str = "JOURNAL";
/// The test hook's environment variable.
pub const FAULT_ENV: &str = "HINFGEN_COMMIT_FAULT";

/// What a commit failed at.
#[derive(Debug, thiserror::Error)]
pub enum CommitError {
    /// Before the commit point: the directory holds the old set.
    #[error("{path}: {source}; nothing was changed")]
    Staging { path: PathBuf, source: std::io::Error },
    /// After the commit point: the next run completes the new set.
    #[error("{path}: {source}; the new files are journaled in {staging} and the next run completes them")]
    Switch { path: PathBuf, staging: PathBuf, source: std::io::Error },
    /// A journal that is not one this protocol writes.
    #[error("{path}: not a commit journal ({message}); remove {staging} by hand")]
    Journal { path: PathBuf, staging: PathBuf, message: String },
    /// A malformed `HINFGEN_COMMIT_FAULT`.
    #[error("{FAULT_ENV}={0:?}: expected kill:K, eio:K or enospc:K with K a whole number")]
    Fault(String),
}

#[derive(Serialize, Deserialize)]
struct Journal {
    replace: Vec<(String, String)>,
    remove: Vec<String>,
}

#[derive(Clone, Copy, Default)]
struct Faults {
    kill: Option<usize>,
    eio: Option<usize>,
    enospc: Option<usize>,
}

fn faults() -> Result<Faults, CommitError> {
    let Ok(spec) = std::env::var(FAULT_ENV) else { return Ok(Faults::default()) };
    if spec.is_empty() {
        return Ok(Faults::default());
    }
    let bad = || CommitError::Fault(spec.clone());
    let (kind, k) = spec.split_once(':').ok_or_else(bad)?;
    // Decimal digits only: `usize::from_str` would also take a leading `+`.
    if k.is_empty() || !k.bytes().all(|b| b.is_ascii_digit()) {
        return Err(bad());
    }
    let k: usize = k.parse().map_err(|_| bad())?;
    let mut f = Faults::default();
    match kind {
        "kill" => f.kill = Some(k),
        "eio" if k >= 1 => f.eio = Some(k),
        "enospc" if k >= 1 => f.enospc = Some(k),
        _ => return Err(bad()),
    }
    Ok(f)
}

/// The generation stamp of a set: `<sha256>  <path>` per file, sorted by path.
pub fn stamp(files: &BTreeMap<PathBuf, String>) -> String {
    let mut out = String::new();
    for (rel, text) in files {
        let digest = Sha256::digest(text.as_bytes());
        let hex: String = digest.iter().map(|b| format!("{b:02x}")).collect();
        out.push_str(&format!("{hex}  {}\n", rel.to_string_lossy()));
    }
    out
}

/// What is wrong with the set the stamp `dir/<stamp_name>` lists: missing or changed files.
pub fn stamp_problems(dir: &Path, stamp_name: &str) -> Vec<String> {
    let path = dir.join(stamp_name);
    let Ok(text) = std::fs::read_to_string(&path) else {
        return vec![format!("{} is missing", path.display())];
    };
    let mut problems = Vec::new();
    for line in text.lines() {
        let (digest, name) = line.split_once("  ").unwrap_or((line, ""));
        let file = dir.join(name);
        match std::fs::read(&file) {
            Ok(bytes) => {
                let hex: String = Sha256::digest(&bytes).iter().map(|b| format!("{b:02x}")).collect();
                if hex != digest {
                    problems.push(format!(
                        "{} is not the file its generation stamp {} lists",
                        file.display(),
                        path.display()
                    ));
                }
            }
            Err(_) => problems.push(format!("{} is missing", file.display())),
        }
    }
    problems
}

/// Whether `out` holds an interrupted commit.
pub fn pending(out: &Path) -> bool {
    out.join(STAGING).exists()
}

fn lock(out: &Path) -> Result<File, CommitError> {
    let staging = |source| CommitError::Staging { path: out.to_owned(), source };
    let dir = File::open(out).map_err(staging)?;
    dir.lock().map_err(staging)?;
    Ok(dir)
}

fn fsync_dir(dir: &Path) -> std::io::Result<()> {
    File::open(dir)?.sync_all()
}

fn switch(out: &Path, journal: &Journal, faults: Faults) -> Result<(), CommitError> {
    let staging = out.join(STAGING);
    let fail = |path: &Path, source| CommitError::Switch { path: path.to_owned(), staging: staging.clone(), source };
    let mut steps = 0usize;
    let step = |steps: &mut usize, path: &Path| -> Result<(), CommitError> {
        *steps += 1;
        if faults.eio == Some(*steps) {
            return Err(fail(path, std::io::Error::from_raw_os_error(5)));
        }
        Ok(())
    };
    let done = |steps: usize| {
        if faults.kill == Some(steps) {
            kill_self();
        }
    };
    done(0);
    let mut touched = vec![out.to_owned()];
    for (staged, rel) in &journal.replace {
        let (source, target) = (staging.join(staged), out.join(rel));
        if !source.exists() {
            continue; // moved by the interrupted run
        }
        step(&mut steps, &target)?;
        let parent = target.parent().unwrap_or(out).to_owned();
        std::fs::create_dir_all(&parent).map_err(|e| fail(&parent, e))?;
        std::fs::rename(&source, &target).map_err(|e| fail(&target, e))?;
        if !touched.contains(&parent) {
            touched.push(parent);
        }
        done(steps);
    }
    for rel in &journal.remove {
        let target = out.join(rel);
        if target.exists() {
            step(&mut steps, &target)?;
            std::fs::remove_file(&target).map_err(|e| fail(&target, e))?;
            done(steps);
        }
        // A removed arm's crate leaves its folders empty: they go too (never `out` itself).
        let mut dir = target.parent();
        while let Some(d) = dir.filter(|d| *d != out && d.starts_with(out)) {
            if std::fs::remove_dir(d).is_err() {
                break;
            }
            dir = d.parent();
        }
    }
    for dir in &touched {
        fsync_dir(dir).map_err(|e| fail(dir, e))?;
    }
    std::fs::remove_file(staging.join(JOURNAL)).map_err(|e| fail(&staging, e))?;
    std::fs::remove_dir_all(&staging).map_err(|e| fail(&staging, e))
}

/// End the process as abruptly as `kill -9`: no unwinding, no destructors, no flushing (std has
/// no kill(2); abort raises SIGABRT).
fn kill_self() -> ! {
    std::process::abort()
}

fn recover_locked(out: &Path, faults: Faults) -> Result<bool, CommitError> {
    let staging = out.join(STAGING);
    if !staging.exists() {
        return Ok(false);
    }
    let journal_path = staging.join(JOURNAL);
    if journal_path.is_file() {
        let text = std::fs::read_to_string(&journal_path).map_err(|source| CommitError::Switch {
            path: journal_path.clone(),
            staging: staging.clone(),
            source,
        })?;
        let journal: Journal = serde_json::from_str(&text).map_err(|e| CommitError::Journal {
            path: journal_path.clone(),
            staging: staging.clone(),
            message: e.to_string(),
        })?;
        switch(out, &journal, faults)?;
    } else {
        std::fs::remove_dir_all(&staging).map_err(|source| CommitError::Staging { path: staging.clone(), source })?;
    }
    Ok(true)
}

/// Complete (roll forward) or drop an interrupted commit in `out`, under its lock. True if
/// there was one.
pub fn recover(out: &Path) -> Result<bool, CommitError> {
    if !pending(out) {
        return Ok(false);
    }
    let _lock = lock(out)?;
    recover_locked(out, Faults::default())
}

/// The folders that creating `out` creates: `out` and its missing parents, innermost first.
fn missing_folders(out: &Path) -> Vec<PathBuf> {
    out.ancestors().take_while(|p| !p.as_os_str().is_empty() && !p.exists()).map(Path::to_owned).collect()
}

/// Write `files` (paths relative to `out`) and remove `remove` as one set. Returns whether an
/// earlier interrupted commit was completed or dropped first. A failure before the commit point
/// leaves the file system as it was: the staging, and any folder the commit created for `out`,
/// are removed again.
pub fn commit(out: &Path, files: &BTreeMap<PathBuf, String>, remove: &[PathBuf]) -> Result<bool, CommitError> {
    let faults = faults()?;
    let created = missing_folders(out);
    let result = commit_into(out, files, remove, faults);
    if matches!(result, Err(CommitError::Staging { .. })) {
        for folder in &created {
            let _ = std::fs::remove_dir(folder); // only ever empty: nothing was switched in
        }
    }
    result
}

fn commit_into(
    out: &Path,
    files: &BTreeMap<PathBuf, String>,
    remove: &[PathBuf],
    faults: Faults,
) -> Result<bool, CommitError> {
    std::fs::create_dir_all(out).map_err(|source| CommitError::Staging { path: out.to_owned(), source })?;
    let _lock = lock(out)?;
    let recovered = recover_locked(out, Faults::default())?;
    let staging = out.join(STAGING);
    let staged = (|| {
        std::fs::create_dir(&staging).map_err(|e| (staging.clone(), e))?;
        let mut replace = Vec::new();
        for (k, (rel, text)) in files.iter().enumerate() {
            let path = staging.join((k + 1).to_string());
            if faults.enospc == Some(k + 1) {
                return Err((path, std::io::Error::from_raw_os_error(28)));
            }
            let mut f = File::create(&path).map_err(|e| (path.clone(), e))?;
            f.write_all(text.as_bytes()).and_then(|()| f.sync_all()).map_err(|e| (path.clone(), e))?;
            replace.push(((k + 1).to_string(), rel.to_string_lossy().into_owned()));
        }
        let journal = Journal { replace, remove: remove.iter().map(|p| p.to_string_lossy().into_owned()).collect() };
        let tmp = staging.join(format!("{JOURNAL}.tmp"));
        let mut f = File::create(&tmp).map_err(|e| (tmp.clone(), e))?;
        let text = serde_json::to_string(&journal).map_err(|e| (tmp.clone(), std::io::Error::other(e)))?;
        f.write_all(text.as_bytes()).and_then(|()| f.sync_all()).map_err(|e| (tmp.clone(), e))?;
        Ok((journal, tmp))
    })();
    let (journal, tmp) = match staged {
        Ok(x) => x,
        Err((path, source)) => {
            let _ = std::fs::remove_dir_all(&staging);
            return Err(CommitError::Staging { path, source });
        }
    };
    // The commit point.
    let fail = |path: &Path, source| CommitError::Switch { path: path.to_owned(), staging: staging.clone(), source };
    std::fs::rename(&tmp, staging.join(JOURNAL)).map_err(|e| {
        let _ = std::fs::remove_dir_all(&staging);
        CommitError::Staging { path: tmp.clone(), source: e }
    })?;
    fsync_dir(&staging).map_err(|e| fail(&staging, e))?;
    switch(out, &journal, faults)?;
    Ok(recovered)
}
