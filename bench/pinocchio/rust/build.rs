//! The benchmarked functions of each arm, copied verbatim from its generated module into
//! `$OUT_DIR/<arm>.rs`, one free function each, and `$OUT_DIR/arms.rs`, the driver's dispatch on
//! the arm's name.
//!
//! The arms: the shipped UR5, Panda and SO-101 (`generated/arms/<arm>/src/lib.rs`) and, when
//! `HINFGEN_BENCH_CHAINS` names a folder, every module `<chain>.rs` in it: the chains cut from
//! other robots that `make bench-pinocchio` derives with design/ and renders with
//! `hinfgen-codegen --module`, as a user's `make ARM=` would.
//!
//! An arm's module holds every function of the arm; at `-C target-cpu=x86-64-v3` its closed-loop
//! Jacobians alone take LLVM many minutes, and a benchmark of the dynamics must not wait for code
//! it never calls. The copied text is the generated code, so what is timed is what users call. One
//! attribute differs: each copy is `#[inline(never)]` where the module says `#[inline]`, so it is
//! compiled as a function of its own, as the arm crate compiles it for its `Arm` impl, and not
//! merged into the driver's timing loop.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The generated functions the driver calls on every arm.
const FUNCTIONS: &[&str] = &[
    "inverse_dynamics",
    "mass_matrix",
    "forward_dynamics",
    "gravity",
    "coriolis_vector",
    "coriolis_matrix",
    "inverse_dynamics_derivatives",
    "forward_dynamics_derivatives",
];
/// The separate functions giving the derivative matrices in three calls, on the shipped UR5 and
/// Panda only.
const SEPARATE: &[&str] = &[
    "inverse_dynamics_dq",
    "inverse_dynamics_dqd",
    "forward_dynamics_dq",
    "forward_dynamics_dqd",
    "mass_matrix_inverse",
];
const SHIPPED: &[&str] = &["ur5", "panda", "so101"];
const WITH_SEPARATE: &[&str] = &["ur5", "panda"];

/// Function `name` of a generated module: its attributes, signature and body, from the line
/// `pub fn name(` back over its `#[...]` lines and on to the closing `}` at column 0.
fn item(source: &str, name: &str, path: &Path) -> String {
    let lines: Vec<&str> = source.lines().collect();
    let head = format!("pub fn {name}(");
    let Some(start) = lines.iter().position(|l| l.starts_with(&head)) else {
        panic!("{}: no function {name}: run `make generate` or `make bench-pinocchio`", path.display());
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

/// The module's joint count, from its `pub const N: usize = …;`.
fn joints(source: &str, path: &Path) -> usize {
    source
        .lines()
        .find_map(|l| l.strip_prefix("pub const N: usize = ")?.strip_suffix(';')?.parse().ok())
        .unwrap_or_else(|| panic!("{}: no `pub const N: usize`", path.display()))
}

fn main() {
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    println!("cargo:rerun-if-env-changed=HINFGEN_BENCH_CHAINS");
    let mut arms: Vec<(String, PathBuf)> = SHIPPED
        .iter()
        .map(|a| (a.to_string(), Path::new("../../../generated/arms").join(a).join("src/lib.rs")))
        .collect();
    if let Some(dir) = std::env::var_os("HINFGEN_BENCH_CHAINS") {
        let dir = PathBuf::from(dir);
        println!("cargo:rerun-if-changed={}", dir.display());
        let entries = std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("HINFGEN_BENCH_CHAINS {}: {e}", dir.display()));
        let mut chains: Vec<(String, PathBuf)> = entries
            .map(|e| e.expect("a folder entry").path())
            .filter(|p| p.extension().is_some_and(|x| x == "rs"))
            .map(|p| (p.file_stem().expect("a file name").to_string_lossy().into_owned(), p))
            .collect();
        chains.sort();
        arms.extend(chains);
    }
    let mut dispatch = String::from(
        "/// ns per call of function `name` of `arm`; None for an unknown arm or function.\n\
         fn ns_per_call(arm: &str, name: &str, iters: usize) -> Option<f64> {\n    match arm {\n",
    );
    let mut names = Vec::new();
    for (arm, path) in &arms {
        println!("cargo:rerun-if-changed={}", path.display());
        let source = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let separate = WITH_SEPARATE.contains(&arm.as_str());
        let wanted = FUNCTIONS.iter().chain(if separate { SEPARATE } else { &[] });
        let items: Vec<String> = wanted.map(|f| item(&source, f, path)).collect();
        let text =
            format!("// Copied by bench/pinocchio/rust/build.rs from {}.\n\n{}\n", path.display(), items.join("\n\n"));
        std::fs::write(out.join(format!("{arm}.rs")), text).expect("write the copied module");
        let n = joints(&source, path);
        let macro_name = if separate { "typed_separate" } else { "typed" };
        writeln!(
            dispatch,
            "        \"{arm}\" => {{\n            mod {arm} {{\n                use hinfgen_generated_base::math;\n                \
             include!(concat!(env!(\"OUT_DIR\"), \"/{arm}.rs\"));\n            }}\n            \
             {macro_name}!({arm}, {n}, name, iters)\n        }}"
        )
        .expect("write to a String");
        names.push(format!("\"{arm}\""));
    }
    dispatch.push_str("        _ => None,\n    }\n}\n");
    dispatch.push_str(&format!(
        "\n/// The arms this driver was built with.\nconst ARMS: &[&str] = &[{}];\n",
        names.join(", ")
    ));
    std::fs::write(out.join("arms.rs"), dispatch).expect("write the dispatch");
}
