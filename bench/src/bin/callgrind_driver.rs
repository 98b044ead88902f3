//! `callgrind_driver ARM FUNCTION rust|casadi_c|rnea ITERATIONS`: call one function ITERATIONS
//! times over the seeded pool, for `valgrind --tool=callgrind` to count instructions. `rust` and
//! `casadi_c` call through flat slices, as the CasADi comparison needs; `rnea` is the planar
//! Newton–Euler baseline. Two runs with different ITERATIONS give instructions per call, repeatable
//! on a noisy machine. It prints the wall time per call [ns] too.

use std::hint::black_box;
use std::time::Instant;

use hinfgen_bench::{CasadiFn, POOL, Pool};

type Call = fn(&[&[f64]], &mut [f64]);

fn run(
    arm: &str,
    name: &str,
    inputs: &[&str],
    lens: &[usize],
    output_len: usize,
    call: Call,
    side: &str,
    iters: usize,
) {
    let pool = Pool::new(7, inputs, lens);
    let states: Vec<Vec<&[f64]>> = (0..POOL).map(|k| pool.get(k)).collect();
    let mut out = vec![0.0; output_len];
    let mut acc = 0.0;
    let start = Instant::now();
    if side == "rust" {
        for i in 0..iters {
            call(black_box(&states[i % POOL]), &mut out);
            acc += out[0];
        }
    } else {
        let mut f = CasadiFn::new(&format!("{arm}_{name}")).expect("CasADi C function");
        for i in 0..iters {
            f.call(black_box(&states[i % POOL]), &mut out);
            acc += out[0];
        }
    }
    let ns = start.elapsed().as_secs_f64() * 1e9 / iters.max(1) as f64;
    println!("{ns:.3} {}", black_box(acc));
}

/// The O(n) recursive Newton–Euler inverse dynamics of `check/src/rnea.rs` on a planar arm, over the
/// same pool the generated `inverse_dynamics` is called with.
fn rnea(arm: &str, iters: usize) {
    macro_rules! try_planar {
        ($m:path, $n:literal) => {{
            use $m as a;
            if arm == a::NAME {
                let chain = hinfgen_check::rnea::Chain {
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
                let mut acc = 0.0;
                let start = Instant::now();
                for i in 0..iters {
                    let s = black_box(&states[i % POOL]);
                    acc += chain.inverse_dynamics(&s[0], &s[1], &s[2])[0];
                }
                let ns = start.elapsed().as_secs_f64() * 1e9 / iters.max(1) as f64;
                println!("{ns:.3} {}", black_box(acc));
                return;
            }
        }};
    }
    macro_rules! try_shipped {
        ($module:ident, $ty:ident, $n:literal) => {
            try_planar!(hinfgen_generated::$module, $n)
        };
    }
    hinfgen_generated::for_each_planar_arm!(try_shipped);
    macro_rules! try_general {
        ($module:ident, $ty:ident, $n:literal) => {
            try_planar!(hinfgen_bench_arms::$module, $n)
        };
    }
    hinfgen_bench_arms::for_each_planar_arm!(try_general);
    eprintln!("no planar arm {arm}");
    std::process::exit(2);
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let [_, arm, name, side, iters] = &args[..] else {
        eprintln!("usage: callgrind_driver ARM FUNCTION rust|casadi_c ITERATIONS");
        std::process::exit(2);
    };
    let iters: usize = iters.parse().expect("ITERATIONS");
    if side == "rnea" {
        rnea(arm, iters);
        return;
    }
    macro_rules! try_arm {
        ($m:path) => {{
            use $m as a;
            if arm == a::NAME {
                let Some(f) = a::FUNCTIONS.iter().find(|f| f.name == name) else {
                    eprintln!("arm {arm} has no function {name}");
                    std::process::exit(2);
                };
                run(arm, name, f.inputs, f.input_lens, f.output_len, f.call, side, iters);
                return;
            }
        }};
    }
    macro_rules! try_shipped {
        ($module:ident, $ty:ident, $n:literal) => {
            try_arm!(hinfgen_generated::$module)
        };
    }
    hinfgen_generated::for_each_arm!(try_shipped);
    macro_rules! try_general {
        ($module:ident, $ty:ident, $n:literal) => {
            try_arm!(hinfgen_bench_arms::$module)
        };
    }
    hinfgen_bench_arms::for_each_arm!(try_general);
    eprintln!("unknown arm {arm}");
    std::process::exit(2);
}
