//! The cross-check against CasADi and the physical properties, for every arm compiled into
//! hinfgen-generated (all by default; `make ARM=...` compiles only that arm).

macro_rules! tests {
    ($module:ident, $ty:ident, $n:literal) => {
        hinfgen_check::arm_tests!(concat!(env!("CARGO_MANIFEST_DIR"), "/../design/ir"), $module, $ty, $n);
    };
}

hinfgen_generated::for_each_arm!(tests);
