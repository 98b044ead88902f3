//! Shared helpers of the root crate's tests.

#![allow(dead_code)]

use std::collections::BTreeMap;

use hinfgen::{Arm, Params};
use serde::Deserialize;

/// The seeded generator of the crate, with a helper for perturbed plants.
pub struct Rng(hinfgen::rng::Rng);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(hinfgen::rng::Rng::new(seed))
    }
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0.uniform(lo, hi)
    }
    pub fn vector<const N: usize>(&mut self, lo: f64, hi: f64) -> [f64; N] {
        self.0.vector(lo, hi)
    }
    /// A plant that differs from the nominal model: every parameter scaled by 0.7..1.3.
    pub fn params<const N: usize>(&mut self, nominal: &Params<N>) -> Params<N> {
        let mut s = |x: &[f64; N]| -> [f64; N] { core::array::from_fn(|i| x[i] * self.uniform(0.7, 1.3)) };
        Params {
            mass: s(&nominal.mass),
            length: s(&nominal.length),
            com: s(&nominal.com),
            inertia: s(&nominal.inertia),
        }
    }
}

/// CasADi evaluations of one function: per port, one row per sample (column-major values).
#[derive(Deserialize)]
pub struct Evaluations {
    pub inputs: BTreeMap<String, Vec<Vec<f64>>>,
    pub outputs: BTreeMap<String, Vec<Vec<f64>>>,
}

#[derive(Deserialize)]
pub struct Reference {
    pub arm: String,
    pub samples: usize,
    pub functions: BTreeMap<String, Evaluations>,
}

/// design/ir/<arm>.reference.json
pub fn reference(arm: &str) -> Reference {
    let path = format!("{}/design/ir/{arm}.reference.json", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

pub fn arr<const N: usize>(x: &[f64]) -> [f64; N] {
    x.try_into().expect("vector length")
}

/// Row-major matrix -> column-major values.
pub fn col_major<const N: usize>(m: &[[f64; N]; N]) -> Vec<f64> {
    (0..N * N).map(|k| m[k % N][k / N]).collect()
}

pub fn norm_inf(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |a, b| a.max(b.abs()))
}

/// ‖a − b‖∞ / ‖b‖∞ (absolute when b = 0).
pub fn rel_err(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let d: Vec<f64> = a.iter().zip(b).map(|(x, y)| x - y).collect();
    let scale = norm_inf(b);
    if scale == 0.0 { norm_inf(&d) } else { norm_inf(&d) / scale }
}

pub fn mat_vec<const N: usize>(m: &[[f64; N]; N], v: &[f64; N]) -> [f64; N] {
    core::array::from_fn(|i| (0..N).map(|j| m[i][j] * v[j]).sum())
}

/// Total energy T + V of a plant with parameters `p`.
pub fn energy<A: Arm<N>, const N: usize>(q: &[f64; N], qd: &[f64; N], p: &Params<N>) -> f64 {
    A::kinetic_energy_param(q, qd, p) + A::potential_energy_param(q, p)
}
