//! Rendering the committed IR gives the committed generated/ files, byte for byte.

mod common;

use hinfgen_codegen::render;

#[test]
fn generated_crate_matches_committed_ir() {
    let root = common::root();
    let files = render::render_crate(&root.join("design/ir"), &render::CrateSpec::main()).expect("renders");
    let diffs = render::differences(&root.join("generated"), &files);
    assert!(diffs.is_empty(), "generated/ is stale, run `make generate`:\n{}", diffs.join("\n"));
}

#[test]
fn rendering_is_deterministic() {
    let root = common::root();
    let a = render::render_crate(&root.join("design/ir"), &render::CrateSpec::main()).expect("renders");
    let b = render::render_crate(&root.join("design/ir"), &render::CrateSpec::main()).expect("renders");
    assert_eq!(a, b);
}

#[test]
fn printer_coverage_module_matches_fixture() {
    let committed = std::fs::read_to_string(common::root().join("codegen/tests/fixtures/printer_coverage.rs"))
        .expect("committed rendering of the fixture");
    assert_eq!(
        common::render_coverage(),
        committed,
        "codegen/tests/fixtures/printer_coverage.rs is stale: run `make fixtures`"
    );
}
