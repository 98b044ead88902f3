//! Generated Rust against CasADi's C for the same graphs: for the paper's arm and every
//! benchmark arm, one criterion group per benchmarked function (the IR's `benchmark` flag,
//! from design/functions.py) with `rust` and `casadi_c` side by side, cycling through a pool
//! of 1024 seeded states. Both sides are called the same way: flat column-major slices in and
//! out (the Rust side through the arm's `FUNCTIONS` table).

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use hinfgen_bench::{CasadiFn, POOL, Pool};

/// One group: the generated Rust function and the CasADi C function on the same pool states.
fn pair(c: &mut Criterion, arm: &str, f: &hinfgen_generated::Function) {
    let pool = Pool::new(7, f.inputs, f.input_lens);
    let states: Vec<Vec<&[f64]>> = (0..POOL).map(|k| pool.get(k)).collect();
    let mut out = vec![0.0f64; f.output_len];
    let mut g = c.benchmark_group(format!("{arm}.{}", f.name));
    let mut i = 0usize;
    g.bench_function("rust", |b| {
        b.iter(|| {
            let k = i % POOL;
            i += 1;
            (f.call)(black_box(&states[k]), &mut out);
            black_box(out[0])
        });
    });
    let mut cf = CasadiFn::new(&format!("{arm}_{}", f.name)).expect("CasADi C function");
    let mut i = 0usize;
    g.bench_function("casadi_c", |b| {
        b.iter(|| {
            let k = i % POOL;
            i += 1;
            cf.call(black_box(&states[k]), &mut out);
            black_box(out[0])
        });
    });
    g.finish();
}

/// The benchmark arms implement their own crate's trait, so they are reached through their
/// modules: `FUNCTIONS` and the nominal constants.
macro_rules! bench_arm {
    ($c:expr, $m:path, $n:literal) => {{
        use $m as a;
        let c: &mut Criterion = $c;
        // Every benchmarked function's `Function` has the same shape in both crates.
        for f in a::FUNCTIONS.iter().filter(|f| f.benchmark) {
            let f = hinfgen_generated::Function {
                name: f.name,
                inputs: f.inputs,
                input_lens: f.input_lens,
                outputs: f.outputs,
                output_len: f.output_len,
                benchmark: f.benchmark,
                call: f.call,
                call_rows: f.call_rows,
            };
            pair(c, a::NAME, &f);
        }
        // The O(n) recursive Newton–Euler inverse dynamics on the same states, for the crossover.
        let chain = hinfgen::rnea::Chain {
            relative_angles: a::RELATIVE_ANGLES,
            angle_offset: a::ANGLE_OFFSET,
            gravity: a::GRAVITY,
            params: hinfgen::PlanarParams {
                mass: a::MASS,
                length: a::LENGTH,
                com: a::COM,
                inertia: a::INERTIA,
                armature: a::ARMATURE,
            },
        };
        let states: Vec<[[f64; $n]; 3]> = Pool::id_states::<$n>();
        let mut g = c.benchmark_group(format!("{}.inverse_dynamics_rnea", a::NAME));
        let mut i = 0usize;
        g.bench_function("rust", |b| {
            b.iter(|| {
                let s = &states[black_box(i % POOL)];
                i += 1;
                black_box(chain.inverse_dynamics(&s[0], &s[1], &s[2]))
            });
        });
        g.finish();
    }};
}

fn functions(c: &mut Criterion) {
    macro_rules! bench_shipped {
        ($module:ident, $ty:ident, $n:literal) => {
            bench_arm!(c, hinfgen_generated::$module, $n)
        };
    }
    hinfgen_generated::for_each_planar_arm!(bench_shipped); // bench_arm! times check/src/rnea.rs beside it
    macro_rules! bench_general {
        ($module:ident, $ty:ident, $n:literal) => {
            bench_arm!(c, hinfgen_bench_arms::$module, $n)
        };
    }
    hinfgen_bench_arms::for_each_arm!(bench_general);
}

fn config() -> Criterion {
    // About 70 benchmarks: short but repeated measurements; ratios are of medians from one run.
    Criterion::default()
        .warm_up_time(Duration::from_millis(400))
        .measurement_time(Duration::from_millis(1500))
        .sample_size(40)
}

criterion_group! { name = benches; config = config(); targets = functions }
criterion_main!(benches);
