//! The generated Rust of every benchmark arm against CasADi's own C code for the same graphs,
//! at the pool's 1024 seeded states: normwise relative error <= 1e-12. Any generator
//! optimisation must keep this (and the main cross-check) passing.

use hinfgen_bench::{CasadiFn, POOL, Pool, col_major};

const RTOL: f64 = 1e-12;

fn close(what: &str, k: usize, rust: &[f64], c: &[f64]) {
    let scale = c.iter().fold(0.0_f64, |a, b| a.max(b.abs()));
    let err = rust.iter().zip(c).fold(0.0_f64, |a, (x, y)| a.max((x - y).abs()));
    assert!(err <= RTOL * scale.max(f64::MIN_POSITIVE), "{what} state {k}: |rust - c| = {err:e}, |c| = {scale:e}");
}

macro_rules! check_arm {
    ($test:ident, $arm:ident, $m:path, $n:literal) => {
        #[test]
        fn $test() {
            use $m as a;
            let arm = stringify!($arm);
            let p = Pool::<$n>::new(11);
            let mut out = vec![0.0; $n * $n];
            let mut c = |f: &str, inputs: &[&[f64]], len: usize| -> Vec<f64> {
                let mut func = CasadiFn::new(&format!("{arm}_{f}")).expect("C function");
                func.call(inputs, &mut out[..len]);
                out[..len].to_vec()
            };
            for k in 0..POOL {
                let (q, qd, qdd, tau, qr, qdr) = (&p.q[k], &p.qd[k], &p.qdd[k], &p.tau[k], &p.q_ref[k], &p.qd_ref[k]);
                close(&format!("{arm}.mass_matrix"), k, &col_major(&a::mass_matrix(q)), &c("mass_matrix", &[q], $n * $n));
                close(&format!("{arm}.coriolis_vector"), k, &a::coriolis_vector(q, qd), &c("coriolis_vector", &[q, qd], $n));
                close(&format!("{arm}.gravity"), k, &a::gravity(q), &c("gravity", &[q], $n));
                close(&format!("{arm}.inverse_dynamics"), k, &a::inverse_dynamics(q, qd, qdd), &c("inverse_dynamics", &[q, qd, qdd], $n));
                close(&format!("{arm}.forward_dynamics"), k, &a::forward_dynamics(q, qd, tau), &c("forward_dynamics", &[q, qd, tau], $n));
                close(&format!("{arm}.computed_torque"), k, &a::computed_torque(q, qd, qr, qdr, qdd), &c("computed_torque", &[q, qd, qr, qdr, qdd], $n));
                close(&format!("{arm}.hinf_torque"), k, &a::hinf_torque(q, qd, qr, qdr, qdd), &c("hinf_torque", &[q, qd, qr, qdr, qdd], $n));
            }
        }
    };
}

check_arm!(paper_2link, paper_2link, hinfgen_generated::paper_2link, 2);

/// Every arm of bench/arms, as codegen listed them.
macro_rules! check_general {
    ($module:ident, $ty:ident, $n:literal) => {
        check_arm!($module, $module, hinfgen_bench_arms::$module, $n);
    };
}

hinfgen_bench_arms::for_each_arm!(check_general);
