//! insta snapshots of the generated code, one per arm and section: the constants, each
//! function, and the arm's `Arm` impl. A changed gain or template shows up as small diffs in
//! exactly the sections it touches; review them with `make review`.

mod common;

use hinfgen_codegen::{ir, render};

#[test]
fn every_arm_section() {
    let files = render::ir_files(&common::root().join("design/ir")).expect("IR directory");
    for path in files {
        let name = path.file_stem().unwrap().to_string_lossy().into_owned();
        let ir = ir::load(&path).expect("committed IR is valid");
        let code =
            render::render_standalone_module(&ir, &format!("design/ir/{name}.json"), "make generate").expect("renders");
        let sections = render::module_sections(&code);
        assert!(sections.len() >= ir.functions.len() + 2, "{name}: constants, functions and impl");
        for (section, text) in sections {
            common::insta_settings().bind(|| insta::assert_snapshot!(format!("{name}__{section}"), text));
        }
    }
}

#[test]
fn sections_cover_the_module() {
    let ir = ir::load(&common::root().join("design/ir/paper_2link.json")).expect("valid");
    let code = render::render_standalone_module(&ir, "design/ir/paper_2link.json", "make generate").expect("renders");
    let sections = render::module_sections(&code);
    let names: Vec<&str> = sections.iter().map(|(s, _)| s.as_str()).collect();
    let functions: Vec<&str> = ir.functions.iter().map(|f| f.name.as_str()).collect();
    assert_eq!(names.first(), Some(&"constants"));
    assert_eq!(names.last(), Some(&"arm_impl"));
    assert_eq!(&names[1..names.len() - 1], &functions[..], "one section per function, in order");
    // Every non-blank line of the module is in exactly one section.
    let joined: String = sections.iter().map(|(_, t)| t.as_str()).collect();
    let lines = |s: &str| s.lines().filter(|l| !l.trim().is_empty()).count();
    assert_eq!(lines(&joined), lines(&code));
}

/// The paper arm's controller in f32 (its crate's module `single`): the same statements as the
/// f64 section's, in f32 types and literals.
#[test]
fn single_precision_controller() {
    let ir = ir::load(&common::root().join("design/ir/paper_2link.json")).expect("valid");
    let iface = hinfgen_codegen::interface::of(&ir).expect("an arm");
    let code =
        render::render_single(&ir, &iface, "design/ir/paper_2link.json", "make generate", "hinfgen_generated_base")
            .expect("renders");
    let sections = render::module_sections(&code);
    let (_, text) = sections.iter().find(|(s, _)| s == "hinf_torque").expect("a hinf_torque section");
    assert!(!text.contains("f64"), "the f32 controller names f64");
    common::insta_settings().bind(|| insta::assert_snapshot!("paper_2link__single__hinf_torque", text));
}
