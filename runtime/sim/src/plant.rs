//! Plant parameter values: which values are physical, and the per-joint friction parameters by
//! index. The file tables that set them (`[plant]`, `[uncertainty]`) are the study's.

use crate::arm::ParamSet;
use crate::friction::JointFriction;

/// The names of the friction parameters, in [`friction_field`]'s order.
pub const FRICTION_NAMES: [&str; 6] = ["sigma0", "sigma1", "sigma2", "fc", "fs", "vs"];

/// Friction parameter `k` (of [`FRICTION_NAMES`]) of a joint.
pub fn friction_field(j: &mut JointFriction, k: usize) -> &mut f64 {
    match k {
        0 => &mut j.sigma0,
        1 => &mut j.sigma1,
        2 => &mut j.sigma2,
        3 => &mut j.fc,
        4 => &mut j.fs,
        _ => &mut j.vs,
    }
}

/// Whether friction parameter `k` must be > 0 (σ₀, F_c, v_s divide) rather than >= 0.
#[must_use]
pub fn friction_strict(k: usize) -> bool {
    matches!(k, 0 | 3 | 5)
}

/// The working range of the physical values, the one the arm files are held to (design's
/// `bounds.py`): `(parameter, smallest mass, largest magnitude of any value, unit)`. A plant far
/// outside it overflows the simulation instead of failing with a message.
pub const BOUNDS: [(&str, f64, f64, &str); 5] = [
    ("mass", 1e-6, 1e6, "[kg]"),
    ("length", 0.0, 1e3, "[m]"),
    ("com", 0.0, 1e3, "[m]"),
    ("inertia", 0.0, 1e6, "[kg m^2]"),
    ("armature", 0.0, 1e6, "[kg m^2]"),
];

/// Masses must lie in their range, a URDF inertia be positive definite, a planar arm's lengths
/// and inertias and every armature be non-negative (a planar com may lie anywhere along the
/// link's line), and every value within [`BOUNDS`]: `(parameter, link, message)` of the first that is not.
pub fn check_physical<P: ParamSet>(p: &P, n: usize) -> Result<(), (usize, usize, String)> {
    for (k, name) in P::NAMES.iter().enumerate() {
        let bound = BOUNDS.iter().find(|b| b.0 == *name);
        for i in 0..n {
            let b = p.block(k, i);
            let bad = match (*name, b.len()) {
                ("mass", _) => (!(1e-6..=1e6).contains(&b[0]))
                    .then(|| format!("a mass must be in [1e-6, 1e6] [kg], got {:e}", b[0])),
                ("inertia", 6) => (!positive_definite(b)).then(|| "the inertia must be positive definite".to_owned()),
                ("length" | "inertia", 1) => (b[0] < 0.0).then(|| format!("{name} must be >= 0")),
                ("armature", _) => (b[0].is_nan() || b[0] < 0.0)
                    .then(|| "an armature must be >= 0 [kg m², kg for a prismatic joint]".to_owned()),
                _ => None,
            };
            let bad = bad.or_else(|| {
                let (_, _, hi, unit) = bound?;
                let worst = b.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
                (worst > *hi)
                    .then(|| format!("{name} values must be at most {hi:e} {unit} in magnitude, got {worst:e}"))
            });
            if let Some(m) = bad {
                return Err((k, i, m));
            }
        }
    }
    Ok(())
}

/// Whether the symmetric matrix of (xx, yy, zz, xy, xz, yz) is positive definite (Sylvester).
#[must_use]
pub fn positive_definite(i: &[f64]) -> bool {
    let [xx, yy, zz, xy, xz, yz] = [i[0], i[1], i[2], i[3], i[4], i[5]];
    let d2 = xx * yy - xy * xy;
    let d3 = xx * (yy * zz - yz * yz) - xy * (xy * zz - yz * xz) + xz * (xy * yz - yy * xz);
    xx > 0.0 && d2 > 0.0 && d3 > 0.0
}
