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
    assert_mentions(
        &error(&d),
        &["functions[0] (mass_matrix)", &format!("instructions[{k}]"), "unknown op \"frobnicate\"", "known ops are"],
    );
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
fn output_named_like_an_input() {
    let mut d = paper();
    first_fn(&mut d)["outputs"][0]["name"] = json!("q");
    assert_mentions(&error(&d), &["functions[0] (mass_matrix): outputs[0]", "\"q\" is already used by", "inputs[0]"]);
}

#[test]
fn two_inputs_with_one_name() {
    let mut d = paper();
    let f = d["functions"].as_array_mut().unwrap().iter_mut().find(|f| f["name"] == "coriolis_vector").unwrap();
    f["inputs"][1]["name"] = json!("q");
    assert_mentions(&error(&d), &["coriolis_vector", "inputs[1]", "\"q\" is already used by"]);
}

#[test]
fn generator_names_are_out_of_reach() {
    // The work array is `_w`: the IR's names cannot start with an underscore.
    let mut d = paper();
    first_fn(&mut d)["inputs"][0]["name"] = json!("_w");
    assert_mentions(&error(&d), &["inputs[0]", "lower-case identifier matching [a-z][a-z0-9_]*"]);
}

#[test]
fn unknown_angle_convention() {
    let mut d = paper();
    d["arm"]["angles"] = json!("sideways");
    assert_mentions(&error(&d), &["bad.json", "unknown variant `sideways`", "absolute", "relative"]);
}

#[test]
fn unknown_reference_direction() {
    let mut d = paper();
    d["arm"]["gravity"]["reference"] = json!("north");
    assert_mentions(&error(&d), &["bad.json", "unknown variant `north`", "up", "down", "horizontal"]);
}

#[test]
fn parameter_nominal_of_wrong_length() {
    let mut d = paper();
    d["arm"]["parameters"][0]["nominal"] = json!([[1.0]]);
    assert_mentions(&error(&d), &["arm.parameters[0]", "nominal must be 2 rows (one per link) of size = 1"]);
}

#[test]
fn missing_angle_offset() {
    let mut d = paper();
    d["arm"].as_object_mut().unwrap().remove("angle_offset");
    assert_mentions(&error(&d), &["bad.json", "arm.angle_offset", "a planar arm needs a finite angle_offset"]);
}

/// A crate whose arms disagree on the interface is an error that names the file, and nothing
/// under the output directory changes.
#[test]
fn arms_with_different_interfaces_are_an_error_and_write_nothing() {
    let dir = std::env::temp_dir().join(format!("hinfgen-bad-ir-{}", std::process::id()));
    let out = dir.join("generated");
    std::fs::create_dir_all(dir.join("ir")).unwrap();
    std::fs::create_dir_all(out.join("src")).unwrap();
    std::fs::write(out.join("src/lib.rs"), "// untouched\n").unwrap();
    std::fs::write(dir.join("ir/paper_2link.json"), paper().to_string()).unwrap();
    let mut d = paper();
    d["arm"]["name"] = json!("zz_other");
    d["functions"].as_array_mut().unwrap().retain(|f| f["name"] != "hinf_torque");
    std::fs::write(dir.join("ir/zz_other.json"), d.to_string()).unwrap();
    let err = render::render_crate(&dir.join("ir"), &render::CrateSpec::main()).unwrap_err().to_string();
    assert_mentions(&err, &["zz_other.json", "differ from the other arms'", "paper_2link.json"]);
    assert_eq!(std::fs::read_to_string(out.join("src/lib.rs")).unwrap(), "// untouched\n");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn parameters_must_come_last() {
    let mut d = paper();
    let f = d["functions"].as_array_mut().unwrap().iter_mut().find(|f| f["name"] == "gravity_param").unwrap();
    f["inputs"].as_array_mut().unwrap().swap(0, 1);
    let ir = ir::parse(&d.to_string(), Path::new("bad.json")).expect("valid IR");
    let err = hinfgen_codegen::interface::of(&ir).unwrap_err();
    assert_mentions(&err, &["gravity_param", "physical parameters must come last"]);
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

#[test]
fn arm_names_reserved_by_the_crate() {
    for name in ["lib", "flat", "core"] {
        let mut d = paper();
        d["arm"]["name"] = json!(name);
        assert_mentions(&error(&d), &["arm.name", &format!("{name:?} is reserved by the generated crate")]);
    }
    let mut d = paper();
    d["arm"]["name"] = json!("planar_params");
    assert_mentions(&error(&d), &["arm.name", "becomes the type PlanarParams"]);
}

#[test]
fn arms_meeting_after_case_conversion() {
    let dir = std::env::temp_dir().join(format!("hinfgen-camel-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("ir")).unwrap();
    std::fs::write(dir.join("ir/paper_2link.json"), paper().to_string()).unwrap();
    let mut d = paper();
    d["arm"]["name"] = json!("paper2link");
    std::fs::write(dir.join("ir/paper2link.json"), d.to_string()).unwrap();
    let err = render::render_crate(&dir.join("ir"), &render::CrateSpec::main()).unwrap_err().to_string();
    assert_mentions(&err, &["both become the type Paper2link"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn effort_must_be_positive() {
    let mut d = paper();
    d["arm"]["joints"][1]["effort"] = json!(-1.0);
    assert_mentions(&error(&d), &["arm.joints[1].effort", "must be finite and > 0, or null"]);
}

/// The index in `exports` of the constant called `name`.
fn export_index(doc: &Value, name: &str) -> usize {
    doc["exports"].as_array().unwrap().iter().position(|e| e["name"] == name).unwrap()
}

#[test]
fn exports_are_required_for_arms() {
    let mut d = paper();
    d.as_object_mut().unwrap().remove("exports");
    assert_mentions(&error(&d), &["bad.json", "exports", "present exactly when `arm` is present"]);
}

#[test]
fn an_f64_export_is_a_finite_number_null_or_minus_inf() {
    let mut d = paper();
    let k = export_index(&d, "Q_MIN");
    assert_eq!(d["exports"][k]["value"], json!(["-inf", "-inf"]));
    d["exports"][k]["value"] = json!(["+inf", "-inf"]);
    assert_mentions(&error(&d), &["(Q_MIN)", "\"+inf\" is not a F64", "null for +infinity or \"-inf\""]);
}

#[test]
fn an_export_value_must_have_its_shape_and_type() {
    let mut d = paper();
    let k = export_index(&d, "KP");
    d["exports"][k]["value"] = json!([[1.0, 0.0]]);
    assert_mentions(&error(&d), &[&format!("exports[{k}] (KP)"), "does not have the shape [2, 2]"]);
    let mut d = paper();
    let k = export_index(&d, "RELATIVE_ANGLES");
    d["exports"][k]["value"] = json!(1.0);
    assert_mentions(&error(&d), &["(RELATIVE_ANGLES)", "1.0 is not a Bool"]);
    let mut d = paper();
    let k = export_index(&d, "NAME");
    d["exports"][k]["type"] = json!("string");
    assert_mentions(&error(&d), &["bad.json", "not a valid IR document", "unknown variant `string`"]);
}

#[test]
fn export_names_are_upper_case_once_and_not_the_templates() {
    let mut d = paper();
    d["exports"][0]["name"] = json!("name");
    assert_mentions(&error(&d), &["exports[0] (name)", "upper-case identifier matching [A-Z][A-Z0-9_]*"]);
    let mut d = paper();
    d["exports"][1]["name"] = json!("NAME");
    assert_mentions(&error(&d), &["exports[1] (NAME)", "is listed twice"]);
    let mut d = paper();
    d["exports"][0]["name"] = json!("FUNCTIONS");
    assert_mentions(&error(&d), &["(FUNCTIONS)", "the generated module defines FUNCTIONS itself"]);
}

#[test]
fn a_trait_export_has_a_shape_the_trait_can_express() {
    let mut d = paper();
    let k = export_index(&d, "W");
    d["exports"][k]["trait_doc"] = json!("The performance weight.");
    assert_mentions(&error(&d), &["(W)", "an Arm trait item is a scalar, an n-vector or an n x n matrix (n = 2)"]);
}

#[test]
fn the_constants_the_templates_read_must_be_exported() {
    let dir = std::env::temp_dir().join(format!("hinfgen-exports-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("ir")).unwrap();
    let mut d = paper();
    let k = export_index(&d, "BETA_STAR");
    d["exports"][k].as_object_mut().unwrap().remove("trait_doc");
    std::fs::write(dir.join("ir/paper_2link.json"), d.to_string()).unwrap();
    let err = render::render_crate(&dir.join("ir"), &render::CrateSpec::main()).unwrap_err().to_string();
    assert_mentions(&err, &["paper_2link.json", "the Arm trait needs the f64 item BETA_STAR"]);
    let mut d = paper();
    let k = export_index(&d, "MASS");
    d["exports"].as_array_mut().unwrap().remove(k);
    std::fs::write(dir.join("ir/paper_2link.json"), d.to_string()).unwrap();
    let err = render::render_crate(&dir.join("ir"), &render::CrateSpec::main()).unwrap_err().to_string();
    assert_mentions(&err, &["NOMINAL needs the f64 constant MASS of shape [2]"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn arms_must_agree_on_the_trait_constants() {
    let dir = std::env::temp_dir().join(format!("hinfgen-trait-consts-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("ir")).unwrap();
    std::fs::write(dir.join("ir/paper_2link.json"), paper().to_string()).unwrap();
    let text = std::fs::read_to_string(common::root().join("design/ir/planar_3link.json")).unwrap();
    let mut other: Value = serde_json::from_str(&text).unwrap();
    let k = export_index(&other, "GRAVITY");
    other["exports"][k]["trait_doc"] = json!("Another doc.");
    std::fs::write(dir.join("ir/planar_3link.json"), other.to_string()).unwrap();
    let err = render::render_crate(&dir.join("ir"), &render::CrateSpec::main()).unwrap_err().to_string();
    assert_mentions(&err, &["planar_3link.json", "its Arm constants", "differ from the other arms'"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn function_of_one_output_left_out_of_single() {
    let mut d = paper();
    first_fn(&mut d)["single"] = json!(false);
    assert_mentions(&error(&d), &["functions[0] (mass_matrix)", "single", "one output"]);
}
