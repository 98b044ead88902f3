//! `callgrind_driver ARM FUNCTION rust|typed|casadi_c|rnea ITERATIONS`: call one function ITERATIONS
//! times over the seeded pool, for `valgrind --tool=callgrind` to count instructions. `rust` and
//! `casadi_c` call through flat slices, as the CasADi comparison needs; `typed` is the call a user
//! makes (`ur5::mass_matrix(&q)`, through the arm's `Arm` impl), as Pinocchio is called. Two runs with
//! different ITERATIONS give instructions per call, repeatable on a noisy machine. It prints the
//! wall time per call [ns] too, which `make bench-pinocchio` uses outside valgrind.

use std::hint::black_box;
use std::time::Instant;

use hinfgen_bench::{CasadiFn, POOL, Pool};
use hinfgen_generated::Arm;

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

/// One dynamics function of arm `A` called through its typed interface over the seeded
/// (q, q̇, q̈ or τ) states; each whole result goes through `black_box`, so all of it is computed
/// and stored, as Pinocchio stores its results in `Data`.
fn typed<A: Arm<N>, const N: usize>(name: &str, iters: usize) {
    fn time<T, const N: usize>(iters: usize, states: &[[[f64; N]; 3]], f: impl Fn(&[[f64; N]; 3]) -> T) -> f64 {
        let start = Instant::now();
        for i in 0..iters {
            let y = f(black_box(&states[i % POOL]));
            black_box(&y);
        }
        start.elapsed().as_secs_f64() * 1e9 / iters.max(1) as f64
    }
    let states: Vec<[[f64; N]; 3]> = Pool::id_states::<N>();
    let ns = match name {
        "inverse_dynamics" => time(iters, &states, |s| A::inverse_dynamics(&s[0], &s[1], &s[2])),
        "mass_matrix" => time(iters, &states, |s| A::mass_matrix(&s[0])),
        "forward_dynamics" => time(iters, &states, |s| A::forward_dynamics(&s[0], &s[1], &s[2])),
        "gravity" => time(iters, &states, |s| A::gravity(&s[0])),
        "coriolis_vector" => time(iters, &states, |s| A::coriolis_vector(&s[0], &s[1])),
        "coriolis_matrix" => time(iters, &states, |s| A::coriolis_matrix(&s[0], &s[1])),
        // the pairs computeRNEADerivatives and computeABADerivatives each give, as two calls
        "inverse_dynamics_derivatives" => time(iters, &states, |s| {
            (A::inverse_dynamics_dq(&s[0], &s[1], &s[2]), A::inverse_dynamics_dqd(&s[0], &s[1]))
        }),
        "forward_dynamics_derivatives" => time(iters, &states, |s| {
            (A::forward_dynamics_dq(&s[0], &s[1], &s[2]), A::forward_dynamics_dqd(&s[0], &s[1], &s[2]))
        }),
        _ => {
            eprintln!("no typed call for {name}");
            std::process::exit(2);
        }
    };
    println!("{ns:.3}");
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
    if side == "typed" {
        macro_rules! try_typed {
            ($module:ident, $ty:ident, $n:literal) => {
                if arm == hinfgen_generated::$module::NAME {
                    typed::<hinfgen_generated::$module::$ty, $n>(name, iters);
                    return;
                }
            };
        }
        hinfgen_generated::for_each_arm!(try_typed);
        eprintln!("no shipped arm {arm}");
        std::process::exit(2);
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
