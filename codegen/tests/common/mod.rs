//! Shared helpers of codegen's tests.

#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// The workspace root (tests run in codegen/).
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The one insta settings helper: snapshots live in codegen/tests/snapshots, named by arm and
/// section.
pub fn insta_settings() -> insta::Settings {
    let mut s = insta::Settings::clone_current();
    s.set_snapshot_path(Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/snapshots"));
    s.set_prepend_module_to_snapshot(false);
    s.set_omit_expression(true);
    s
}
