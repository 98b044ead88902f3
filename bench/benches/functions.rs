//! Generated Rust against CasADi's C for the same graphs: for every benchmark arm, one
//! criterion group per function with `rust` and `casadi_c` side by side, cycling through a pool
//! of 1024 seeded states.

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use hinfgen_bench::{CasadiFn, POOL, Pool};

/// One group: the generated Rust function and the CasADi C function on the same pool states.
fn pair<'p, R, const K: usize>(
    c: &mut Criterion,
    arm: &str,
    function: &str,
    out_len: usize,
    mut rust: impl FnMut(usize) -> R,
    inputs: impl Fn(usize) -> [&'p [f64]; K],
) {
    let mut g = c.benchmark_group(format!("{arm}.{function}"));
    let mut i = 0usize;
    g.bench_function("rust", |b| {
        b.iter(|| {
            let k = i % POOL;
            i += 1;
            black_box(rust(black_box(k)))
        })
    });
    let mut f = CasadiFn::new(&format!("{arm}_{function}")).expect("CasADi C function");
    let mut out = vec![0.0f64; out_len];
    let mut i = 0usize;
    g.bench_function("casadi_c", |b| {
        b.iter(|| {
            let k = i % POOL;
            i += 1;
            f.call(&inputs(black_box(k)), &mut out);
            black_box(out[0])
        })
    });
    g.finish();
}

macro_rules! bench_arm {
    ($c:expr, $arm:ident, $m:path, $n:literal) => {{
        use $m as a;
        let arm = stringify!($arm);
        let p = Pool::<$n>::new(7);
        let c: &mut Criterion = $c;
        let n = $n;
        pair(c, arm, "mass_matrix", n * n, |k| a::mass_matrix(&p.q[k]), |k| [&p.q[k][..]]);
        pair(c, arm, "coriolis_vector", n, |k| a::coriolis_vector(&p.q[k], &p.qd[k]), |k| [&p.q[k][..], &p.qd[k][..]]);
        pair(c, arm, "gravity", n, |k| a::gravity(&p.q[k]), |k| [&p.q[k][..]]);
        pair(c, arm, "inverse_dynamics", n, |k| a::inverse_dynamics(&p.q[k], &p.qd[k], &p.qdd[k]), |k| {
            [&p.q[k][..], &p.qd[k][..], &p.qdd[k][..]]
        });
        pair(c, arm, "forward_dynamics", n, |k| a::forward_dynamics(&p.q[k], &p.qd[k], &p.tau[k]), |k| {
            [&p.q[k][..], &p.qd[k][..], &p.tau[k][..]]
        });
        pair(c, arm, "computed_torque", n, |k| a::computed_torque(&p.q[k], &p.qd[k], &p.q_ref[k], &p.qd_ref[k], &p.qdd[k]), |k| {
            [&p.q[k][..], &p.qd[k][..], &p.q_ref[k][..], &p.qd_ref[k][..], &p.qdd[k][..]]
        });
        // The O(n) recursive Newton–Euler inverse dynamics on the same states, for the crossover.
        let chain = hinfgen::rnea::Chain {
            relative_angles: a::RELATIVE_ANGLES,
            angle_offset: a::ANGLE_OFFSET,
            gravity: a::GRAVITY,
            params: hinfgen::Params { mass: a::MASS, length: a::LENGTH, com: a::COM, inertia: a::INERTIA },
        };
        let mut g = c.benchmark_group(format!("{arm}.inverse_dynamics_rnea"));
        let mut i = 0usize;
        g.bench_function("rust", |b| {
            b.iter(|| {
                let k = black_box(i % POOL);
                i += 1;
                black_box(chain.inverse_dynamics(&p.q[k], &p.qd[k], &p.qdd[k]))
            })
        });
        g.finish();
        pair(c, arm, "hinf_torque", n, |k| a::hinf_torque(&p.q[k], &p.qd[k], &p.q_ref[k], &p.qd_ref[k], &p.qdd[k]), |k| {
            [&p.q[k][..], &p.qd[k][..], &p.q_ref[k][..], &p.qd_ref[k][..], &p.qdd[k][..]]
        });
    }};
}

fn functions(c: &mut Criterion) {
    bench_arm!(c, paper_2link, hinfgen_generated::paper_2link, 2);
    // Every arm of bench/arms, as codegen listed them.
    macro_rules! bench_general {
        ($module:ident, $ty:ident, $n:literal) => {
            bench_arm!(c, $module, hinfgen_bench_arms::$module, $n)
        };
    }
    hinfgen_bench_arms::for_each_arm!(bench_general);
}

fn config() -> Criterion {
    // 112 benchmarks: short but repeated measurements; ratios are of medians from one run.
    Criterion::default().warm_up_time(Duration::from_millis(400)).measurement_time(Duration::from_millis(1500)).sample_size(40)
}

criterion_group! { name = benches; config = config(); targets = functions }
criterion_main!(benches);
