//! The benchmarked functions of the shipped UR5 and Panda, copied verbatim from their generated
//! modules (`generated/arms/<arm>/src/lib.rs`) into `$OUT_DIR/<arm>.rs`, one free function each.
//!
//! The arm crates hold every function of an arm; at `-C target-cpu=x86-64-v3` their closed-loop
//! Jacobians alone take LLVM many minutes, and a benchmark of the dynamics must not wait for code
//! it never calls. The copied text is the shipped code, so what is timed is what users call. One
//! attribute differs: each copy is `#[inline(never)]` where the module says `#[inline]`, so it is
//! compiled as a function of its own, as the arm crate compiles it for its `Arm` impl, and not
//! merged into the driver's timing loop.

use std::path::Path;

/// The generated functions the driver calls.
const FUNCTIONS: &[&str] = &[
    "inverse_dynamics",
    "mass_matrix",
    "forward_dynamics",
    "gravity",
    "coriolis_vector",
    "coriolis_matrix",
    "inverse_dynamics_dq",
    "inverse_dynamics_dqd",
    "forward_dynamics_dq",
    "forward_dynamics_dqd",
    "mass_matrix_inverse",
    "inverse_dynamics_derivatives",
    "forward_dynamics_derivatives",
];

/// Function `name` of a generated module: its attributes, signature and body, from the line
/// `pub fn name(` back over its `#[...]` lines and on to the closing `}` at column 0.
fn item(source: &str, name: &str, path: &Path) -> String {
    let lines: Vec<&str> = source.lines().collect();
    let head = format!("pub fn {name}(");
    let Some(start) = lines.iter().position(|l| l.starts_with(&head)) else {
        panic!("{}: no function {name}: run `make generate`", path.display());
    };
    let mut first = start;
    while first > 0 && lines[first - 1].starts_with("#[") {
        first -= 1;
    }
    let end = start + lines[start..].iter().position(|l| *l == "}").expect("a closing brace at column 0");
    let text = lines[first..=end].join("\n");
    let inline = text.lines().position(|l| l == "#[inline]").filter(|&k| k < start - first);
    let Some(k) = inline else {
        panic!("{}: function {name} is not `#[inline]` as the generated functions are", path.display());
    };
    let mut lines: Vec<&str> = text.lines().collect();
    lines[k] = "#[inline(never)]";
    lines.join("\n")
}

fn main() {
    let out = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR");
    for arm in ["ur5", "panda"] {
        let path = Path::new("../../../generated/arms").join(arm).join("src/lib.rs");
        println!("cargo:rerun-if-changed={}", path.display());
        let source = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let items: Vec<String> = FUNCTIONS.iter().map(|f| item(&source, f, &path)).collect();
        let text =
            format!("// Copied by bench/pinocchio/rust/build.rs from {}.\n\n{}\n", path.display(), items.join("\n\n"));
        std::fs::write(Path::new(&out).join(format!("{arm}.rs")), text).expect("write the copied module");
    }
}
