//! The generated Rust of every benchmark arm against CasADi's own C code for the same graphs,
//! at the pool's 1024 seeded states, for every benchmarked function: normwise relative error
//! <= 1e-12. Any generator optimisation must keep this (and hinfgen-check's cross-check) passing.

use hinfgen_bench::{CasadiFn, POOL, Pool};
use hinfgen_core::vec::rel_err;

const RTOL: f64 = 1e-12;

fn check(arm: &str, name: &str, inputs: &[&str], lens: &[usize], output_len: usize, call: fn(&[&[f64]], &mut [f64])) {
    let pool = Pool::new(11, inputs, lens);
    let mut c = CasadiFn::new(&format!("{arm}_{name}")).expect("C function");
    let (mut rust, mut casadi) = (vec![0.0; output_len], vec![0.0; output_len]);
    for k in 0..POOL {
        let x = pool.get(k);
        call(&x, &mut rust);
        c.call(&x, &mut casadi);
        let err = rel_err(&rust, &casadi);
        assert!(err <= RTOL, "{arm}.{name} state {k}: relative error {err:e}");
    }
}

macro_rules! check_arm {
    ($test:ident, $m:path) => {
        #[test]
        fn $test() {
            use $m as a;
            let mut checked = 0;
            for f in a::FUNCTIONS.iter().filter(|f| f.benchmark) {
                check(a::NAME, f.name, f.inputs, f.input_lens, f.output_len, f.call);
                checked += 1;
            }
            assert!(checked > 0, "no benchmarked functions");
        }
    };
}

macro_rules! check_shipped {
    ($module:ident, $ty:ident, $n:literal) => {
        check_arm!($module, hinfgen_generated::$module);
    };
}

hinfgen_generated::for_each_arm!(check_shipped);

macro_rules! check_general {
    ($module:ident, $ty:ident, $n:literal) => {
        check_arm!($module, hinfgen_bench_arms::$module);
    };
}

hinfgen_bench_arms::for_each_arm!(check_general);
