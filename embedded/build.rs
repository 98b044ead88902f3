//! Writes the firmware's tables into OUT_DIR: the CasADi reference states of the two arms'
//! controller (`hinf_torque`) and forward dynamics (design/ir/<arm>.reference.json), and the
//! f32 error bound derived for each (`make f32-error` writes them to target/f32-error/<arm>.json).
//! Also puts memory.x where the linker finds it.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The arms and functions the firmware evaluates, with each function's ports in its signature's order.
const ARMS: [&str; 2] = ["paper_2link", "ur5"];
const FUNCTIONS: [(&str, &[&str]); 2] = [
    ("hinf_torque", &["q", "qd", "q_ref", "qd_ref", "qdd_ref", "kp", "kv", "p21", "p22", "r"]),
    ("forward_dynamics", &["q", "qd", "tau"]),
];

fn read_json(path: &Path, hint: &str) -> serde_json::Value {
    println!("cargo:rerun-if-changed={}", path.display());
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}; {hint}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn floats(v: &serde_json::Value) -> String {
    let xs: Vec<String> = v
        .as_array()
        .expect("an array of numbers")
        .iter()
        .map(|x| format!("{:?}", x.as_f64().expect("a number")))
        .collect();
    format!("&[{}]", xs.join(", "))
}

fn main() {
    let root = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").unwrap()).join("..");
    let out = PathBuf::from(std::env::var("OUT_DIR").unwrap());
    std::fs::copy("memory.x", out.join("memory.x")).expect("memory.x");
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rerun-if-changed=memory.x");
    let bounds_dir = std::env::var("HINFGEN_F32_BOUNDS").map_or_else(|_| root.join("target/f32-error"), PathBuf::from);
    println!("cargo:rerun-if-env-changed=HINFGEN_F32_BOUNDS");
    let mut src = String::new();
    for arm in ARMS {
        let reference = read_json(&root.join(format!("design/ir/{arm}.reference.json")), "run `make design`");
        let bounds = read_json(&bounds_dir.join(format!("{arm}.json")), "run `make f32-error` first");
        for (function, ports) in FUNCTIONS {
            let evals = &reference["functions"][function];
            let output = evals["outputs"].as_object().expect("outputs").values().next().expect("one output");
            let samples = output.as_array().expect("samples").len();
            let upper = format!("{}_{}", arm.to_uppercase(), function.to_uppercase());
            writeln!(src, "/// CasADi's `{function}` of `{arm}` at its {samples} reference states: inputs in signature order, output.").unwrap();
            writeln!(src, "pub const {upper}: &[(&[&[f64]], &[f64])] = &[").unwrap();
            for k in 0..samples {
                let inputs: Vec<String> = ports.iter().map(|p| floats(&evals["inputs"][*p][k])).collect();
                writeln!(src, "    (&[{}], {}),", inputs.join(", "), floats(&output[k])).unwrap();
            }
            writeln!(src, "];").unwrap();
            let bound = bounds
                .as_array()
                .expect("a list of functions")
                .iter()
                .find(|f| f["function"] == function)
                .and_then(|f| f["bound"].as_f64())
                .unwrap_or_else(|| panic!("{arm}: no f32 bound of {function}; run `make f32-error`"));
            writeln!(
                src,
                "/// The f32 error bound of `{arm}::{function}` derived over 10^5 states, as ||d||/(1 + ||f64||)."
            )
            .unwrap();
            writeln!(src, "pub const {upper}_BOUND: f64 = {bound:?};").unwrap();
        }
    }
    std::fs::write(out.join("references.rs"), src).expect("references.rs");
}
