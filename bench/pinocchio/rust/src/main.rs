//! `typed_driver ARM FUNCTION ITERATIONS`: call one generated function of an arm ITERATIONS times
//! over a seeded pool of states, as its users call it (`ur5::mass_matrix(&q)`: the generated
//! function's text, copied by build.rs), and print the wall time per call [ns]. The arms are the
//! shipped UR5, Panda and SO-101 and the chains `make bench-pinocchio` derives (build.rs).
//! `make bench-pinocchio` runs it beside Pinocchio's C++ (`../bench.cpp`) for the times, and under
//! `valgrind --tool=callgrind` at two ITERATIONS for the instructions per call.
//!
//! Each whole result goes through `black_box`, so all of it is computed and stored, as Pinocchio
//! stores its results in `Data`. The derivative functions give what one Pinocchio call leaves in
//! `Data`: `inverse_dynamics_derivatives` ∂ID/∂q, ∂ID/∂q̇ and M = ∂ID/∂q̈ (computeRNEADerivatives),
//! `forward_dynamics_derivatives` ∂FD/∂q, ∂FD/∂q̇ and M⁻¹ = ∂FD/∂τ (computeABADerivatives); the
//! names joined by `+` are the same matrices from the separate functions, three calls.

use std::hint::black_box;
use std::time::Instant;

/// Size of the state pool the calls cycle through (no single repeated state).
const POOL: usize = 1024;

/// `POOL` seeded (q, q̇, q̈) states of an `N`-joint arm; the third entry is τ for the forward
/// dynamics. q in [−π, π), q̇ in [−2, 2), q̈ in [−5, 5) (τ then in [−5, 5) N m).
fn states<const N: usize>() -> Vec<[[f64; N]; 3]> {
    let pi = std::f64::consts::PI;
    let ranges = [(-pi, pi), (-2.0, 2.0), (-5.0, 5.0)];
    let mut rng = hinfgen_core::Rng::new(7);
    (0..POOL).map(|_| ranges.map(|(lo, hi)| std::array::from_fn(|_| rng.uniform(lo, hi)))).collect()
}

fn time<T, const N: usize>(iters: usize, states: &[[[f64; N]; 3]], f: impl Fn(&[[f64; N]; 3]) -> T) -> f64 {
    let start = Instant::now();
    for i in 0..iters {
        let y = f(black_box(&states[i % POOL]));
        black_box(&y);
    }
    start.elapsed().as_secs_f64() * 1e9 / iters.max(1) as f64
}

/// ns per call of function `$name` of the arm module `$a` with `$n` joints, or None if the driver
/// does not call that function.
macro_rules! typed {
    ($a:ident, $n:literal, $name:expr, $iters:expr) => {{
        use $a as a;
        let (s, iters) = (states::<$n>(), $iters);
        Some(match $name {
            "inverse_dynamics" => time(iters, &s, |x| a::inverse_dynamics(&x[0], &x[1], &x[2])),
            "mass_matrix" => time(iters, &s, |x| a::mass_matrix(&x[0])),
            "forward_dynamics" => time(iters, &s, |x| a::forward_dynamics(&x[0], &x[1], &x[2])),
            "gravity" => time(iters, &s, |x| a::gravity(&x[0])),
            "coriolis_vector" => time(iters, &s, |x| a::coriolis_vector(&x[0], &x[1])),
            "coriolis_matrix" => time(iters, &s, |x| a::coriolis_matrix(&x[0], &x[1])),
            "inverse_dynamics_derivatives" => time(iters, &s, |x| a::inverse_dynamics_derivatives(&x[0], &x[1], &x[2])),
            "forward_dynamics_derivatives" => time(iters, &s, |x| a::forward_dynamics_derivatives(&x[0], &x[1], &x[2])),
            _ => None?,
        })
    }};
}

/// As `typed!`, and the derivative matrices from the separate functions (three calls), for the
/// arms whose modules build.rs copied those functions into.
macro_rules! typed_separate {
    ($a:ident, $n:literal, $name:expr, $iters:expr) => {{
        use $a as a;
        let (s, iters) = (states::<$n>(), $iters);
        match $name {
            // the same matrices from the separate functions, three calls
            "inverse_dynamics_dq+inverse_dynamics_dqd+mass_matrix" => Some(time(iters, &s, |x| {
                (
                    a::inverse_dynamics_dq(&x[0], &x[1], &x[2]),
                    a::inverse_dynamics_dqd(&x[0], &x[1]),
                    a::mass_matrix(&x[0]),
                )
            })),
            "forward_dynamics_dq+forward_dynamics_dqd+mass_matrix_inverse" => Some(time(iters, &s, |x| {
                (
                    a::forward_dynamics_dq(&x[0], &x[1], &x[2]),
                    a::forward_dynamics_dqd(&x[0], &x[1], &x[2]),
                    a::mass_matrix_inverse(&x[0]),
                )
            })),
            _ => typed!($a, $n, $name, $iters),
        }
    }};
}

// `ns_per_call(arm, name, iters)` and `ARMS`, written by build.rs: one `typed!` or
// `typed_separate!` per arm, on the module of the functions it copied.
include!(concat!(env!("OUT_DIR"), "/arms.rs"));

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let [_, arm, name, iters] = &args[..] else {
        eprintln!("usage: typed_driver ARM FUNCTION ITERATIONS (arms: {})", ARMS.join(", "));
        std::process::exit(2);
    };
    let Ok(iters) = iters.parse::<usize>() else {
        eprintln!("typed_driver: ITERATIONS {iters:?} is not a count (a non-negative integer)");
        std::process::exit(2);
    };
    let Some(ns) = ns_per_call(arm, name, iters) else {
        eprintln!("typed_driver: no function {name:?} of arm {arm:?} here (arms: {})", ARMS.join(", "));
        std::process::exit(2);
    };
    println!("{ns:.3}");
}
