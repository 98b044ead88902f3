//! The scaling study's timing harness (tools/scaling.py): built against a crate `arm` holding
//! one generated arm, it times the trait's functions over a pool of 1024 seeded states, 20
//! passes per run, and prints the median of 15 runs in ns per call.

use std::hint::black_box;
use std::time::Instant;

use arm::Arm;

fn median_ns<T>(pool: &[T], f: impl Fn(&T) -> f64) -> f64 {
    let mut runs: Vec<f64> = (0..15)
        .map(|_| {
            let t = Instant::now();
            let mut acc = 0.0;
            for _ in 0..20 {
                for p in pool {
                    acc += f(black_box(p));
                }
            }
            black_box(acc);
            t.elapsed().as_nanos() as f64 / (20.0 * pool.len() as f64)
        })
        .collect();
    runs.sort_by(f64::total_cmp);
    runs[runs.len() / 2]
}

fn time<A: Arm<N>, const N: usize>() {
    let mut rng = hinfgen_core::Rng::new(0x9E37_79B9_7F4A_7C15);
    let pool: Vec<[[f64; N]; 3]> =
        (0..1024).map(|_| [rng.vector(-3.0, 3.0), rng.vector(-2.0, 2.0), rng.vector(-5.0, 5.0)]).collect();
    println!("mass_matrix {}", median_ns(&pool, |p| A::mass_matrix(&p[0])[0][0]));
    println!("inverse_dynamics {}", median_ns(&pool, |p| A::inverse_dynamics(&p[0], &p[1], &p[2])[0]));
    println!("forward_dynamics {}", median_ns(&pool, |p| A::forward_dynamics(&p[0], &p[1], &p[2])[0]));
    println!("hinf_torque {}", median_ns(&pool, |p| A::hinf_torque(&p[0], &p[1], &p[0], &p[1], &p[2], &A::DESIGN)[0]));
}

macro_rules! time_arm {
    ($module:ident, $ty:ident, $n:literal) => {
        time::<arm::$module::$ty, $n>();
    };
}

fn main() {
    arm::for_each_arm!(time_arm);
}
