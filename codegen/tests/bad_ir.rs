//! Bad IR gets an error naming the file, the place and the problem; codegen never panics on it.

mod common;

use std::path::Path;

use hinfgen_codegen::{ir, render};
use serde_json::{Value, json};

fn paper() -> Value {
    let text = std::fs::read_to_string(common::root().join("design/ir/paper_2link.json")).unwrap();
    serde_json::from_str(&text).unwrap()
}

/// Parse `doc` as IR and return the error message (the test fails if it parses).
fn error(doc: &Value) -> String {
    match ir::parse(&doc.to_string(), Path::new("bad.json")) {
        Ok(_) => panic!("bad IR was accepted"),
        Err(e) => e.to_string(),
    }
}

fn first_fn(doc: &mut Value) -> &mut Value {
    &mut doc["functions"][0]
}

/// Index of the first instruction of mass_matrix with this op.
fn index_of(doc: &Value, op: &str) -> usize {
    doc["functions"][0]["instructions"].as_array().unwrap().iter().position(|i| i["op"] == op).unwrap()
}

fn assert_mentions(msg: &str, parts: &[&str]) {
    for p in parts {
        assert!(msg.contains(p), "message {msg:?} does not mention {p:?}");
    }
}

#[test]
fn committed_ir_is_valid() {
    ir::parse(&paper().to_string(), Path::new("paper_2link.json")).expect("valid");
}

#[test]
fn not_json() {
    let e = ir::parse("{ not json", Path::new("bad.json")).unwrap_err().to_string();
    assert_mentions(&e, &["bad.json", "not a valid IR document"]);
}

#[test]
fn wrong_schema_version() {
    let mut d = paper();
    d["schema_version"] = json!(99);
    assert_mentions(&error(&d), &["bad.json", "schema_version", "99", "make design"]);
}

#[test]
fn unknown_top_level_key() {
    let mut d = paper();
    d["extra"] = json!(1);
    assert_mentions(&error(&d), &["bad.json", "unknown field `extra`"]);
}

#[test]
fn unknown_op() {
    let mut d = paper();
    let k = index_of(&d, "cos");
    first_fn(&mut d)["instructions"][k]["op"] = json!("frobnicate");
    assert_mentions(&error(&d), &["functions[0] (mass_matrix)", &format!("instructions[{k}]"), "unknown op \"frobnicate\"", "known ops are"]);
}

#[test]
fn undefined_temporary() {
    let mut d = paper();
    let k = index_of(&d, "cos");
    first_fn(&mut d)["instructions"][k]["args"] = json!([999]);
    assert_mentions(&error(&d), &[&format!("instructions[{k}]"), "temporary 999 is used before it is defined"]);
}

#[test]
fn temporary_defined_twice() {
    let mut d = paper();
    let k = index_of(&d, "cos");
    let first = first_fn(&mut d)["instructions"][0]["out"].clone();
    first_fn(&mut d)["instructions"][k]["out"] = first.clone();
    assert_mentions(&error(&d), &[&format!("instructions[{k}]"), &format!("temporary {first} is defined twice")]);
}

#[test]
fn wrong_arity() {
    let mut d = paper();
    let k = index_of(&d, "cos");
    first_fn(&mut d)["instructions"][k]["args"] = json!([0, 0]);
    assert_mentions(&error(&d), &[&format!("instructions[{k}] (cos)"), "needs 1 args, has 2"]);
}

#[test]
fn input_element_out_of_range() {
    let mut d = paper();
    let k = index_of(&d, "input");
    first_fn(&mut d)["instructions"][k]["nz"] = json!(7);
    assert_mentions(&error(&d), &[&format!("instructions[{k}] (input)"), "element 7 is out of range", "\"q\""]);
}

#[test]
fn output_never_written() {
    let mut d = paper();
    let f = first_fn(&mut d);
    let instrs = f["instructions"].as_array_mut().unwrap();
    let last_output = instrs.iter().rposition(|i| i["op"] == "output").unwrap();
    instrs.remove(last_output);
    assert_mentions(&error(&d), &["mass_matrix", "output \"m\" element", "never written"]);
}

#[test]
fn output_shape_mismatch() {
    let mut d = paper();
    first_fn(&mut d)["outputs"][0]["shape"] = json!([1, 1]);
    assert_mentions(&error(&d), &["mass_matrix", "out of range for output \"m\""]);
}

#[test]
fn constant_dimension_mismatch() {
    let mut d = paper();
    d["constants"]["kp"] = json!([[1.0]]);
    assert_mentions(&error(&d), &["constants.kp", "must be 2x2"]);
}

#[test]
fn op_count_mismatch() {
    let mut d = paper();
    first_fn(&mut d)["op_count"] = json!(1);
    assert_mentions(&error(&d), &["mass_matrix", "op_count 1"]);
}

#[test]
fn bad_function_name() {
    let mut d = paper();
    first_fn(&mut d)["name"] = json!("Mass Matrix");
    assert_mentions(&error(&d), &["functions[0]", "lower-case identifier"]);
}

#[test]
fn missing_interface_function_is_an_error_and_writes_nothing() {
    let dir = std::env::temp_dir().join(format!("hinfgen-bad-ir-{}", std::process::id()));
    let out = dir.join("generated");
    std::fs::create_dir_all(dir.join("ir")).unwrap();
    std::fs::create_dir_all(out.join("src")).unwrap();
    std::fs::write(out.join("src/lib.rs"), "// untouched\n").unwrap();
    let mut d = paper();
    d["functions"].as_array_mut().unwrap().retain(|f| f["name"] != "hinf_torque");
    std::fs::write(dir.join("ir/paper_2link.json"), d.to_string()).unwrap();
    let err = render::render_crate(&dir.join("ir"), &render::CrateSpec::main()).unwrap_err().to_string();
    assert_mentions(&err, &["paper_2link.json", "function hinf_torque is missing"]);
    assert_eq!(std::fs::read_to_string(out.join("src/lib.rs")).unwrap(), "// untouched\n");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn certificate_must_follow_from_beta_and_r() {
    let mut d = paper();
    d["certificate"]["gamma_star"] = json!(1.0);
    assert_mentions(&error(&d), &["bad.json", "certificate", "do not follow from beta_star and r"]);
}

#[test]
fn certificate_is_required_for_arms() {
    let mut d = paper();
    d.as_object_mut().unwrap().remove("certificate");
    assert_mentions(&error(&d), &["certificate", "present exactly when `arm` is present"]);
}
