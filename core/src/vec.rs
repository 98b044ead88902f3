//! Flat vectors and row-major matrices, as the generated functions and reference files use them.

/// Row-major matrix → column-major values, written into `out` (length N²).
pub fn col_major_into<const N: usize>(m: &[[f64; N]; N], out: &mut [f64]) {
    for (k, x) in out.iter_mut().enumerate().take(N * N) {
        *x = m[k % N][k / N];
    }
}

/// ‖x‖∞.
#[must_use]
pub fn norm_inf(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |a, b| a.max(b.abs()))
}

/// ‖a − b‖∞.
#[must_use]
pub fn diff_inf(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).fold(0.0, |m, (x, y)| m.max((x - y).abs()))
}

/// ‖a − b‖∞ / ‖b‖∞, absolute when b = 0. Panics if the lengths differ.
#[must_use]
pub fn rel_err(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len(), "rel_err: lengths differ");
    let scale = norm_inf(b);
    if scale == 0.0 { diff_inf(a, b) } else { diff_inf(a, b) / scale }
}

/// m v.
#[must_use]
pub fn mat_vec<const N: usize>(m: &[[f64; N]; N], v: &[f64; N]) -> [f64; N] {
    core::array::from_fn(|i| (0..N).map(|j| m[i][j] * v[j]).sum())
}
