//! Compile CasADi's C code of the benchmarked functions (target/bench/casadi_c, written by
//! `make bench-generate`) at -O3 for the generic x86-64 target, the same target the Rust side
//! builds for (no -march, no target-cpu).

fn main() {
    let dir = std::path::Path::new("../target/bench/casadi_c");
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .expect("target/bench/casadi_c: run `make bench-generate`")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "c"))
        .collect();
    files.sort();
    let mut build = cc::Build::new();
    build.opt_level(3).warnings(false);
    for f in &files {
        println!("cargo:rerun-if-changed={}", f.display());
        build.file(f);
    }
    println!("cargo:rerun-if-changed={}", dir.display());
    build.compile("hinfgen_casadi_c");
}
