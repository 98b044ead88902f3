//! A payload carried by the last link of a URDF arm, folded into that link's inertial parameters
//! so the `*_param` functions of the generated code see the arm and its payload as one plant.
//!
//! Two rigid bodies fixed to each other are one body: masses add, the centre of mass is the
//! mass-weighted mean, and each inertia moves to the common centre of mass by the parallel-axis
//! theorem, I = Σ (I_c,k + m_k (|d_k|² 1 − d_k d_kᵀ)) with d_k the offset of body k's centre.

use crate::arm::{ParamSet, SpatialParams};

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
    (out.mass[k], out.com[k], out.inertia[k]) = combine(p.mass[k], p.com[k], p.inertia[k], payload);
    out
}

/// The body of mass `m1`, centre `c1` and inertia `i1` (about `c1`) with `payload` fixed to it:
/// its mass, centre of mass and inertia about that centre.
fn combine(m1: f64, c1: [f64; 3], i1: [f64; 6], payload: &Payload) -> (f64, [f64; 3], [f64; 6]) {
    let (m2, c2, i2) = (payload.mass, payload.com, payload.inertia);
    let m = m1 + m2;
    let c: [f64; 3] = core::array::from_fn(|j| (m1 * c1[j] + m2 * c2[j]) / m);
    let d1: [f64; 3] = core::array::from_fn(|j| c1[j] - c[j]);
    let d2: [f64; 3] = core::array::from_fn(|j| c2[j] - c[j]);
    let (s1, s2) = (parallel(m1, d1), parallel(m2, d2));
    (m, c, core::array::from_fn(|j| i1[j] + s1[j] + i2[j] + s2[j]))
}

/// Any arm's parameters `p`, of `links` links, with `payload` rigidly attached to the last link,
/// through [`ParamSet::block`]: a URDF arm's (mass, com 3, inertia 6) as [`attach`] does, and a
/// planar arm's (mass, com along the link, inertia about z). A planar arm's last joint frame has
/// x along the link and z normal to the plane, so its payload must sit at `[x, 0, 0]`; of the
/// payload's own inertia only zz acts. Errors are `(field, message)`, the field relative to a
/// payload table (`payload.com`).
pub fn attach_to<P: ParamSet>(p: &P, links: usize, payload: &Payload) -> Result<P, (String, String)> {
    let find = |name: &str| P::NAMES.iter().position(|n| *n == name);
    let (Some(km), Some(kc), Some(ki)) = (find("mass"), find("com"), find("inertia")) else {
        return Err(("payload".into(), format!("this arm's parameters ({}) take no payload", P::NAMES.join(", "))));
    };
    let k = links - 1;
    let mut out = *p;
    let m1 = p.block(km, k)[0];
    match (P::SIZES[kc], P::SIZES[ki]) {
        (3, 6) => {
            let (c1, i1) = (p.block(kc, k), p.block(ki, k));
            let (m, c, i) = combine(m1, core::array::from_fn(|j| c1[j]), core::array::from_fn(|j| i1[j]), payload);
            out.block_mut(km, k)[0] = m;
            out.block_mut(kc, k).copy_from_slice(&c);
            out.block_mut(ki, k).copy_from_slice(&i);
        }
        (1, 1) => {
            if payload.com[1] != 0.0 || payload.com[2] != 0.0 {
                return Err((
                    "payload.com".into(),
                    "a planar arm's payload must lie along its last link: [x, 0, 0] [m] from the last joint".into(),
                ));
            }
            let (c1, i1) = (p.block(kc, k)[0], p.block(ki, k)[0]);
            let (m, c, i) = combine(m1, [c1, 0.0, 0.0], [0.0, 0.0, i1, 0.0, 0.0, 0.0], payload);
            out.block_mut(km, k)[0] = m;
            out.block_mut(kc, k)[0] = c[0];
            out.block_mut(ki, k)[0] = i[2];
        }
        (c, i) => {
            return Err((
                "payload".into(),
                format!("no payload rule for com of {c} and inertia of {i} numbers per link"),
            ));
        }
    }
    Ok(out)
}
