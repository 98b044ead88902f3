// The scaling study's timing harness (design/scaling.py fills in the arm and N).
use std::hint::black_box;
use std::time::Instant;
use arm::{ARM} as a;
fn main() {
    let mut s = 0x9E3779B97F4A7C15u64;
    let mut u = || {
        s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    let pool: Vec<[[f64; N]; 3]> = (0..1024)
        .map(|_| [std::array::from_fn(|_| 3.0 * u()), std::array::from_fn(|_| 2.0 * u()), std::array::from_fn(|_| 5.0 * u())])
        .collect();
    let time = |f: &dyn Fn(&[[f64; N]; 3]) -> f64| {
        let mut runs: Vec<f64> = (0..15).map(|_| {
            let t = Instant::now();
            let mut acc = 0.0;
            for _ in 0..20 { for p in &pool { acc += f(black_box(p)); } }
            black_box(acc);
            t.elapsed().as_nanos() as f64 / (20.0 * 1024.0)
        }).collect();
        runs.sort_by(f64::total_cmp);
        runs[7]
    };
    println!("mass_matrix {}", time(&|p| a::mass_matrix(&p[0])[0][0]));
    println!("inverse_dynamics {}", time(&|p| a::inverse_dynamics(&p[0], &p[1], &p[2])[0]));
    println!("forward_dynamics {}", time(&|p| a::forward_dynamics(&p[0], &p[1], &p[2])[0]));
    println!("hinf_torque {}", time(&|p| a::hinf_torque(&p[0], &p[1], &p[0], &p[1], &p[2])[0]));
}
