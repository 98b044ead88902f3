//! insta snapshots of the generated code: every shipped arm, and the printer-coverage fixture.
//! A changed template or derivation shows up as a snapshot diff; review with `make review`.

mod common;

use hinfgen_codegen::{ir, render};

#[test]
fn every_arm_module() {
    let files = render::ir_files(&common::root().join("design/ir")).expect("IR directory");
    assert!(files.len() >= 3, "expected the shipped arms, found {files:?}");
    for path in files {
        let name = path.file_stem().unwrap().to_string_lossy().into_owned();
        let ir = ir::load(&path).expect("committed IR is valid");
        let code = render::render_module(&ir, &format!("design/ir/{name}.json")).expect("renders");
        common::insta_settings().bind(|| insta::assert_snapshot!(name, code));
    }
}

#[test]
fn printer_coverage() {
    let code = common::render_coverage();
    common::insta_settings().bind(|| insta::assert_snapshot!("printer_coverage", code));
}
