//! What hinfgen's simulator, its checks and its benchmarks share: the seeded generator and the
//! vector helpers for comparing results. `no_std`, no dependencies.
#![no_std]

pub mod rng;
pub mod vec;

pub use rng::Rng;
