//! `hinfgen.time_rust`: the Rust ns per call of an arm's `mass_matrix` or
//! `forward_dynamics`, called directly on `[f64; N]` arrays in a Rust loop (no flat layout, no
//! Python), compiled exactly as the extension is, so `make bench-python` can set the batched
//! call's cost per state beside it.

use std::hint::black_box;
use std::time::Instant;

use hinfgen_generated::Arm;

/// The wall time per call [ns] of `function` over the states (`q`, `qd`, `tau` flat, n per
/// state), once per round.
pub fn time<A: Arm<N>, const N: usize>(
    function: &str,
    q: &[f64],
    qd: &[f64],
    tau: &[f64],
    rounds: usize,
) -> Result<Vec<f64>, String> {
    let states = |x: &[f64]| -> Vec<[f64; N]> { x.chunks_exact(N).map(|c| core::array::from_fn(|i| c[i])).collect() };
    let (q, qd, tau) = (states(q), states(qd), states(tau));
    if q.is_empty() || qd.len() != q.len() || tau.len() != q.len() {
        return Err("q, qd, tau: must hold the same number (> 0) of states".to_owned());
    }
    let per_call = |run: &dyn Fn()| -> f64 {
        let t0 = Instant::now();
        run();
        t0.elapsed().as_secs_f64() * 1e9 / q.len() as f64
    };
    let one: Box<dyn Fn()> = match function {
        "mass_matrix" => Box::new(|| {
            for x in &q {
                black_box(A::mass_matrix(black_box(x)));
            }
        }),
        "forward_dynamics" => Box::new(|| {
            for ((x, v), t) in q.iter().zip(&qd).zip(&tau) {
                black_box(A::forward_dynamics(black_box(x), black_box(v), black_box(t)));
            }
        }),
        other => return Err(format!("function: must be \"mass_matrix\" or \"forward_dynamics\", got {other:?}")),
    };
    Ok((0..rounds.max(1)).map(|_| per_call(&*one)).collect())
}
