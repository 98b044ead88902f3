//! Every generated function against CasADi's own evaluations of the same graph.

use std::collections::BTreeMap;
use std::path::Path;

use hinfgen_core::vec::rel_err;
use hinfgen_generated::Arm;
use serde::Deserialize;

/// Normwise relative error allowed between generated Rust and CasADi,
/// ‖rust − casadi‖∞ / ‖casadi‖∞ (absolute where CasADi's value is 0), where the function is well
/// conditioned. Both evaluate the same SSA graph in the same order, so they differ only where
/// libm and the C library round a transcendental differently (by an ulp or so).
pub const RTOL: f64 = 1e-12;

/// Where a function is ill-conditioned at a sample (forward dynamics of a nearly singular M),
/// an ulp of difference in a sine is amplified like an ulp of difference in the inputs. The
/// allowed error there is this factor times the output's measured change under a relative
/// perturbation of [`PERTURB_ULPS`] ulps of every input.
pub const SENSITIVITY_FACTOR: f64 = 100.0;

/// Size of the input perturbation that measures a sample's conditioning, in ulps.
pub const PERTURB_ULPS: f64 = 4.0;

/// max over two perturbed copies of the inputs of ‖f(x̃) − f(x)‖∞ / ‖f(x)‖∞.
fn sensitivity(f: &hinfgen_generated::Function, inputs: &[&[f64]], y: &[f64]) -> f64 {
    let mut worst: f64 = 0.0;
    let mut out = vec![0.0; y.len()];
    for trial in 0..2_usize {
        let perturbed: Vec<Vec<f64>> = inputs
            .iter()
            .enumerate()
            .map(|(i, x)| {
                x.iter()
                    .enumerate()
                    .map(|(j, v)| {
                        let sign = if (i + j + trial) % 2 == 0 { 1.0 } else { -1.0 };
                        v * (1.0 + sign * PERTURB_ULPS * f64::EPSILON)
                    })
                    .collect()
            })
            .collect();
        let refs: Vec<&[f64]> = perturbed.iter().map(Vec::as_slice).collect();
        (f.call)(&refs, &mut out);
        worst = worst.max(rel_err(&out, y));
    }
    worst
}

/// CasADi evaluations of one function: per port, one row per sample (column-major values).
#[derive(Debug, Deserialize)]
pub struct Evaluations {
    /// Input values by port name.
    pub inputs: BTreeMap<String, Vec<Vec<f64>>>,
    /// Output values by port name.
    pub outputs: BTreeMap<String, Vec<Vec<f64>>>,
}

/// design/ir/<arm>.reference.json
#[derive(Debug, Deserialize)]
pub struct Reference {
    /// The arm's name.
    pub arm: String,
    /// Samples per function.
    pub samples: usize,
    /// Evaluations by function name.
    pub functions: BTreeMap<String, Evaluations>,
}

/// Read a reference file; panics naming the file if it is missing or malformed.
#[must_use]
pub fn load(path: &Path) -> Reference {
    // design/'s journaled commit (docs/commit-protocol.md): while `.commit/` exists the IR
    // directory may hold old and new files side by side.
    if let Some(dir) = path.parent()
        && dir.join(".commit").exists()
    {
        panic!("{}: holds an interrupted commit (.commit/); run `make design` to complete it", dir.display());
    }
    let text = std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("{}: {e}; run `make design` to write it", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Check every function of arm `A` at every sample of its reference file; returns the number
/// of evaluations compared. Panics with the function, sample, error and both values on failure.
pub fn check<A: Arm<N>, const N: usize>(path: &Path) -> usize {
    let r = load(path);
    assert_eq!(r.arm, A::NAME, "{}: reference of another arm", path.display());
    let ours: Vec<&str> = A::FUNCTIONS.iter().chain(A::TUPLE_FUNCTIONS).map(|f| f.name).collect();
    let theirs: Vec<&str> = r.functions.keys().map(String::as_str).collect();
    let mut sorted = ours.clone();
    sorted.sort_unstable();
    assert_eq!(sorted, theirs, "{}: the generated functions and the reference's differ", A::NAME);
    let mut checked = 0;
    for f in A::FUNCTIONS.iter().chain(A::TUPLE_FUNCTIONS) {
        let e = &r.functions[f.name];
        let theirs: Vec<&str> = e.outputs.keys().map(String::as_str).collect();
        let mut sorted = f.outputs.to_vec();
        sorted.sort_unstable();
        assert_eq!(sorted, theirs, "{}::{}: outputs", A::NAME, f.name);
        for o in f.outputs {
            assert_eq!(e.outputs[*o].len(), r.samples, "{}::{} {o}: sample count", A::NAME, f.name);
        }
        let out_name = f.outputs.join(", ");
        let want: Vec<Vec<f64>> =
            (0..r.samples).map(|k| f.outputs.iter().flat_map(|o| e.outputs[*o][k].iter().copied()).collect()).collect();
        let mut got = vec![0.0; f.output_len];
        for (k, want_k) in want.iter().enumerate() {
            let inputs: Vec<&[f64]> = f.inputs.iter().map(|port| e.inputs[*port][k].as_slice()).collect();
            for (port, (x, len)) in f.inputs.iter().zip(inputs.iter().zip(f.input_lens)) {
                assert_eq!(x.len(), *len, "{}::{} input {port}: length", A::NAME, f.name);
            }
            (f.call)(&inputs, &mut got);
            let err = rel_err(&got, want_k);
            let tol = RTOL.max(SENSITIVITY_FACTOR * sensitivity(f, &inputs, &got));
            assert!(
                err <= tol,
                "{}::{} sample {k}: relative error {err:.3e} > {tol:.3e}\n  rust   {got:?}\n  casadi {want_k:?} ({out_name})",
                A::NAME,
                f.name
            );
            checked += 1;
        }
    }
    assert!(checked > 0, "{}: nothing was checked", A::NAME);
    checked
}
