//! `callgrind_driver ARM FUNCTION rust|casadi_c ITERATIONS`: call one function ITERATIONS times
//! over the seeded pool, for `valgrind --tool=callgrind` to count instructions. Two runs with
//! different ITERATIONS give instructions per call, repeatable on a noisy machine.

use std::hint::black_box;

use hinfgen_bench::{CasadiFn, POOL, Pool};

fn run<const K: usize>(side: &str, symbol: &str, iters: usize, out_len: usize, rust: impl Fn(usize) -> f64, inputs: impl Fn(usize) -> [Vec<f64>; K]) {
    let pool: Vec<[Vec<f64>; K]> = (0..POOL).map(&inputs).collect();
    let mut acc = 0.0;
    if side == "rust" {
        for i in 0..iters {
            acc += rust(black_box(i % POOL));
        }
    } else {
        let mut f = CasadiFn::new(symbol).expect("CasADi C function");
        let mut out = vec![0.0; out_len];
        for i in 0..iters {
            let p = &pool[black_box(i % POOL)];
            let refs: [&[f64]; K] = std::array::from_fn(|j| &p[j][..]);
            f.call(&refs, &mut out);
            acc += out[0];
        }
    }
    black_box(acc);
}

macro_rules! arm {
    ($arm:ident, $m:path, $n:literal, $f:expr, $side:expr, $iters:expr) => {{
        use $m as a;
        let p = Pool::<$n>::new(7);
        let sym = format!("{}_{}", stringify!($arm), $f);
        let v = |x: &[f64; $n]| x.to_vec();
        match $f {
            "mass_matrix" => run($side, &sym, $iters, $n * $n, |k| a::mass_matrix(&p.q[k])[0][0], |k| [v(&p.q[k])]),
            "coriolis_vector" => run($side, &sym, $iters, $n, |k| a::coriolis_vector(&p.q[k], &p.qd[k])[0], |k| [v(&p.q[k]), v(&p.qd[k])]),
            "gravity" => run($side, &sym, $iters, $n, |k| a::gravity(&p.q[k])[0], |k| [v(&p.q[k])]),
            "inverse_dynamics" => run($side, &sym, $iters, $n, |k| a::inverse_dynamics(&p.q[k], &p.qd[k], &p.qdd[k])[0], |k| {
                [v(&p.q[k]), v(&p.qd[k]), v(&p.qdd[k])]
            }),
            "forward_dynamics" => run($side, &sym, $iters, $n, |k| a::forward_dynamics(&p.q[k], &p.qd[k], &p.tau[k])[0], |k| {
                [v(&p.q[k]), v(&p.qd[k]), v(&p.tau[k])]
            }),
            "computed_torque" => run($side, &sym, $iters, $n, |k| a::computed_torque(&p.q[k], &p.qd[k], &p.q_ref[k], &p.qd_ref[k], &p.qdd[k])[0], |k| {
                [v(&p.q[k]), v(&p.qd[k]), v(&p.q_ref[k]), v(&p.qd_ref[k]), v(&p.qdd[k])]
            }),
            "hinf_torque" => run($side, &sym, $iters, $n, |k| a::hinf_torque(&p.q[k], &p.qd[k], &p.q_ref[k], &p.qd_ref[k], &p.qdd[k])[0], |k| {
                [v(&p.q[k]), v(&p.qd[k]), v(&p.q_ref[k]), v(&p.qd_ref[k]), v(&p.qdd[k])]
            }),
            other => panic!("unknown function {other}"),
        }
    }};
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let [_, arm, f, side, iters] = &args[..] else {
        eprintln!("usage: callgrind_driver ARM FUNCTION rust|casadi_c ITERATIONS");
        std::process::exit(2);
    };
    let iters: usize = iters.parse().expect("ITERATIONS");
    let (f, side) = (f.as_str(), side.as_str());
    if arm == "paper_2link" {
        arm!(paper_2link, hinfgen_generated::paper_2link, 2, f, side, iters);
        return;
    }
    // Every arm of bench/arms, as codegen listed them.
    macro_rules! try_general {
        ($module:ident, $ty:ident, $n:literal) => {
            if arm == stringify!($module) {
                arm!($module, hinfgen_bench_arms::$module, $n, f, side, iters);
                return;
            }
        };
    }
    hinfgen_bench_arms::for_each_arm!(try_general);
    eprintln!("unknown arm {arm}");
    std::process::exit(2);
}
