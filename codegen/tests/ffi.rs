//! The C ABI that codegen renders beside the generated crate (`ffi/`): insta snapshots of each
//! arm's Rust module, its block of the C header and its C++ class, and the agreement of the
//! Rust and C spellings of every argument.

mod common;

use hinfgen_codegen::{ffi, ir, render};

fn views() -> Vec<(String, ffi::ArmFfiView)> {
    let files = render::ir_files(&common::root().join("design/ir")).expect("IR directory");
    files
        .iter()
        .map(|path| {
            let ir = ir::load(path).expect("committed IR is valid");
            (ir.module_name(), ffi::view_of(&ir).expect("every shipped arm has a C ABI"))
        })
        .collect()
}

#[test]
fn every_arm_ffi_section() {
    for (name, view) in views() {
        let rust = ffi::render_arm_module(&view, "make generate").expect("renders");
        let c = ffi::render_arm_header(&view).expect("renders");
        let cpp = ffi::render_arm_cpp(&view).expect("renders");
        for (section, text) in [("rust", rust), ("c", c), ("cpp", cpp)] {
            common::insta_settings().bind(|| insta::assert_snapshot!(format!("ffi__{name}__{section}"), text));
        }
    }
}

/// The number of doubles a Rust FFI type points to (`*const [[f64; 3]; 6]` is 18, `f64` 1).
fn rust_numel(ty: &str) -> usize {
    ty.split(';').skip(1).map(|d| d.trim_matches(|c: char| !c.is_ascii_digit()).parse::<usize>().unwrap()).product()
}

/// The number of doubles a C parameter declares (`const double q[6]` is 6, `double r` 1).
fn c_numel(param: &str) -> usize {
    param.split_once('[').map_or(1, |(_, rest)| rest.trim_end_matches(']').parse().unwrap())
}

#[test]
fn rust_and_c_agree_on_every_argument() {
    for (name, view) in views() {
        let ir = ir::load(&common::root().join(format!("design/ir/{name}.json"))).unwrap();
        assert_eq!(view.functions.len(), ir.functions.len(), "{name}: one entry per generated function");
        for (f, g) in view.functions.iter().zip(&ir.functions) {
            assert_eq!(f.symbol, format!("hinfgen_{name}_{}", g.name));
            assert_eq!(f.args.len(), g.inputs.len() + g.outputs.len(), "{}", f.symbol);
            for (a, port) in f.args.iter().zip(g.inputs.iter().chain(&g.outputs)) {
                assert_eq!(a.name, port.name, "{}", f.symbol);
                assert_eq!(rust_numel(&a.rust_ty), port.numel(), "{} {}: Rust type {}", f.symbol, a.name, a.rust_ty);
                assert_eq!(c_numel(&a.c_param), port.numel(), "{} {}: C parameter {}", f.symbol, a.name, a.c_param);
            }
        }
        assert_eq!(view.laws.iter().map(|l| l.name.as_str()).collect::<Vec<_>>(), ["computed_torque", "hinf_torque"]);
    }
}

#[test]
fn the_header_declares_every_exported_symbol() {
    let files = ffi::render_ffi(&common::root().join("design/ir"), "make generate").expect("renders");
    let header = &files[std::path::Path::new("include/hinfgen.h")];
    for (path, text) in &files {
        if path.extension().is_some_and(|e| e == "rs") {
            for line in text.lines() {
                if let Some(rest) = line.split("extern \"C\" fn ").nth(1) {
                    let symbol: String = rest.chars().take_while(|c| c.is_ascii_alphanumeric() || *c == '_').collect();
                    assert!(header.contains(&format!(" {symbol}(")), "{symbol} is not declared in hinfgen.h");
                }
            }
        }
    }
}
