//! `make bench-sweep`'s measurement: the Monte Carlo sweeps of `benches/sweep/<arm>.toml` (the
//! paper arm, the UR5, the Panda), each with the law and the plant called apart (the simulator
//! before the fused closed-loop functions) and fused, on 1 and on every thread, in one run.
//! Prints one JSON object per line: arm, evaluation, threads, samples, RK4 steps, seconds.
//!
//! `cargo run --release --example bench_sweep [-- ARM EVALUATION THREADS]` (one measurement, for
//! a profiler) or without arguments (every one).

use std::path::Path;
use std::time::Instant;

use hinfgen::Arm;
use hinfgen::robustness::Uncertainty;
use hinfgen::sim::Evaluation;
use hinfgen::study::{self, Study};

/// One sweep's timing: (samples, RK4 steps, seconds), best of `rounds`.
fn time_sweep<A: Arm<N>, const N: usize>(evaluation: Evaluation, threads: usize, rounds: usize) -> (usize, f64, f64) {
    let path = format!("{}/benches/sweep/{}.toml", env!("CARGO_MANIFEST_DIR"), A::NAME);
    let f = study::load(Path::new(&path)).unwrap_or_else(|e| panic!("{e}"));
    let s = Study::new(f, &path).unwrap_or_else(|e| panic!("{e}"));
    let u = s.file.uncertainty.clone().expect("a bench study has an [uncertainty] table");
    let plan = Uncertainty::new::<A>(&s, &u).unwrap_or_else(|e| panic!("{e}")).with_evaluation(evaluation);
    let plant = s.plant::<A>().unwrap_or_else(|e| panic!("{e}"));
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("a thread pool");
    let steps = (s.file.horizon / s.file.step).round() * (plan.samples() * plan.run_names().len()) as f64;
    let mut best = f64::INFINITY;
    for _ in 0..rounds {
        let t0 = Instant::now();
        let sweep = pool.install(|| plan.run::<A>(&s, &plant, &|| {}));
        best = best.min(t0.elapsed().as_secs_f64());
        let failed = sweep.runs.iter().map(|r| r.summary().failed).fold(0.0, f64::max);
        assert!(failed == 0.0, "{}: {failed} of the bench sweep's runs failed", A::NAME);
    }
    (plan.samples(), steps, best)
}

fn measure<A: Arm<N>, const N: usize>(evaluation: Evaluation, threads: usize, rounds: usize) {
    let (samples, steps, seconds) = time_sweep::<A, N>(evaluation, threads, rounds);
    let name = match evaluation {
        Evaluation::Fused => "fused",
        Evaluation::Separate => "separate",
    };
    println!(
        "{{\"arm\": \"{}\", \"n\": {N}, \"evaluation\": \"{name}\", \"threads\": {threads}, \"samples\": {samples}, \
         \"steps\": {steps}, \"seconds\": {seconds}}}",
        A::NAME
    );
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let all = std::thread::available_parallelism().map_or(1, usize::from);
    let evaluations = [Evaluation::Separate, Evaluation::Fused];
    let which = |a: &str| args.is_empty() || args[0] == a;
    let eval_of = |e: &Evaluation| {
        matches!(
            (args.get(1).map(String::as_str), e),
            (None, _) | (Some("separate"), Evaluation::Separate) | (Some("fused"), Evaluation::Fused)
        )
    };
    let threads: Vec<usize> = match args.get(2) {
        Some(t) => vec![t.parse().expect("THREADS is a number")],
        None if all > 1 => vec![1, all],
        None => vec![1],
    };
    let rounds = if args.is_empty() { 3 } else { 1 };
    for e in evaluations.iter().filter(|e| eval_of(e)) {
        for &t in &threads {
            if which("paper_2link") {
                measure::<hinfgen::arm::Paper2link, 2>(*e, t, rounds);
            }
            if which("ur5") {
                measure::<hinfgen::arm::Ur5, 6>(*e, t, rounds);
            }
            if which("panda") {
                measure::<hinfgen::arm::Panda, 7>(*e, t, rounds);
            }
        }
    }
}
