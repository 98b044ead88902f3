//! A payload carried by the last link of a URDF arm, folded into that link's inertial parameters
//! so the `*_param` functions of the generated code see the arm and its payload as one plant.
//!
//! Two rigid bodies fixed to each other are one body: masses add, the centre of mass is the
//! mass-weighted mean, and each inertia moves to the common centre of mass by the parallel-axis
//! theorem, I = Σ (I_c,k + m_k (|d_k|² 1 − d_k d_kᵀ)) with d_k the offset of body k's centre.

use crate::arm::SpatialParams;

/// A rigid payload, in the frame of the last joint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Payload {
    /// Mass [kg] (> 0).
    pub mass: f64,
    /// Centre of mass in the last joint's frame [m].
    pub com: [f64; 3],
    /// Inertia about its centre of mass, in the last joint's frame: xx, yy, zz, xy, xz, yz [kg m²].
    pub inertia: [f64; 6],
}

/// Inertia about a centre of mass shifted by `d`, for a body of mass `m`: the parallel-axis term.
fn parallel(m: f64, d: [f64; 3]) -> [f64; 6] {
    let [x, y, z] = d;
    [m * (y * y + z * z), m * (x * x + z * z), m * (x * x + y * y), -m * x * y, -m * x * z, -m * y * z]
}

/// `p` with `payload` rigidly attached to the last link.
#[must_use]
pub fn attach<const N: usize>(p: &SpatialParams<N>, payload: &Payload) -> SpatialParams<N> {
    let mut out = *p;
    let k = N - 1;
    let (m1, c1, i1) = (p.mass[k], p.com[k], p.inertia[k]);
    let (m2, c2, i2) = (payload.mass, payload.com, payload.inertia);
    let m = m1 + m2;
    let c: [f64; 3] = core::array::from_fn(|j| (m1 * c1[j] + m2 * c2[j]) / m);
    let d1: [f64; 3] = core::array::from_fn(|j| c1[j] - c[j]);
    let d2: [f64; 3] = core::array::from_fn(|j| c2[j] - c[j]);
    let (s1, s2) = (parallel(m1, d1), parallel(m2, d2));
    out.mass[k] = m;
    out.com[k] = c;
    out.inertia[k] = core::array::from_fn(|j| i1[j] + s1[j] + i2[j] + s2[j]);
    out
}
