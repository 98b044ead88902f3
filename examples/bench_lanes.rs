//! `make bench-sweep`'s measurement of SIMD lanes across samples: each arm's closed-loop H∞
//! function on two plants per call (the arm crate's `lanes` module, cargo feature `lanes`)
//! against the f64 function called once per plant, at the arm's reference samples (CasADi's
//! inputs in `design/ir/<arm>.reference.json`). It first checks that every lane is the f64
//! result bit for bit, then prints one JSON object per arm: ns per plant evaluation of each.
//!
//! `cargo run --release --features lanes --example bench_lanes`

use std::hint::black_box;
use std::path::Path;
use std::time::Instant;

use hinfgen_generated::{Arm, Function, math::lanes::PairCall};

const FUNCTION: &str = "closed_loop_hinf_torque";
/// Plant evaluations per timed round, and rounds.
const EVALUATIONS: usize = 200_000;
const ROUNDS: usize = 9;

/// The reference's inputs of `f` at every sample, in `f.inputs` order.
fn samples(arm: &str, f: &Function) -> Vec<Vec<Vec<f64>>> {
    let path = Path::new("design/ir").join(format!("{arm}.reference.json"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let json: serde_json::Value = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let inputs = &json["functions"][f.name]["inputs"];
    let count = json["samples"].as_u64().expect("samples") as usize;
    (0..count)
        .map(|k| {
            f.inputs
                .iter()
                .map(|name| {
                    inputs[*name][k].as_array().expect("values").iter().map(|v| v.as_f64().expect("a number")).collect()
                })
                .collect()
        })
        .collect()
}

fn measure<A: Arm<N>, const N: usize>(lanes: &[PairCall]) {
    let scalar = A::TUPLE_FUNCTIONS.iter().find(|f| f.name == FUNCTION).expect("the closed-loop function");
    let pair = lanes.iter().find(|f| f.name == FUNCTION).expect("its lanes");
    let data = samples(A::NAME, scalar);
    let slices: Vec<Vec<&[f64]>> = data.iter().map(|s| s.iter().map(Vec::as_slice).collect()).collect();
    let pairs = slices.len() / 2;
    let (mut a, mut b) = (vec![0.0; scalar.output_len], vec![0.0; scalar.output_len]);
    let (mut want_a, mut want_b) = (a.clone(), b.clone());
    for p in 0..pairs {
        let (x, y) = (&slices[2 * p], &slices[2 * p + 1]);
        (scalar.call)(x, &mut want_a);
        (scalar.call)(y, &mut want_b);
        (pair.call)([x, y], [&mut a, &mut b]);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&a), bits(&want_a), "{}: lane 0 of pair {p} differs from the f64 function", A::NAME);
        assert_eq!(bits(&b), bits(&want_b), "{}: lane 1 of pair {p} differs from the f64 function", A::NAME);
    }
    // The two timed in alternation, round by round, so that a noisy machine slows both alike;
    // the best round of each is kept.
    let (mut one, mut two) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..ROUNDS {
        let t0 = Instant::now();
        for k in 0..EVALUATIONS {
            (scalar.call)(black_box(&slices[k % (2 * pairs)]), &mut a);
            black_box(&a);
        }
        one = one.min(t0.elapsed().as_secs_f64() * 1e9 / EVALUATIONS as f64);
        let t0 = Instant::now();
        for k in 0..EVALUATIONS / 2 {
            let p = k % pairs;
            (pair.call)(black_box([&slices[2 * p], &slices[2 * p + 1]]), [&mut a, &mut b]);
            black_box((&a, &b));
        }
        two = two.min(t0.elapsed().as_secs_f64() * 1e9 / EVALUATIONS as f64);
    }
    println!(
        "{{\"arm\": \"{}\", \"n\": {N}, \"function\": \"{FUNCTION}\", \"f64_ns\": {one}, \"lanes_ns\": {two}}}",
        A::NAME
    );
}

fn main() {
    measure::<hinfgen::arm::Paper2link, 2>(&hinfgen_generated::paper_2link::lanes::FUNCTIONS);
    measure::<hinfgen::arm::Ur5, 6>(&hinfgen_generated::ur5::lanes::FUNCTIONS);
    measure::<hinfgen::arm::Panda, 7>(&hinfgen_generated::panda::lanes::FUNCTIONS);
}
