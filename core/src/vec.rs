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

/// Cholesky succeeds (all pivots > 0) exactly when a symmetric matrix is positive definite.
#[must_use]
pub fn is_positive_definite<const N: usize>(m: &[[f64; N]; N]) -> bool {
    let mut l = [[0.0; N]; N];
    for j in 0..N {
        let d = m[j][j] - (0..j).map(|k| l[j][k] * l[j][k]).sum::<f64>();
        if d <= 0.0 || !d.is_finite() {
            return false;
        }
        l[j][j] = libm::sqrt(d);
        for i in j + 1..N {
            l[i][j] = (m[i][j] - (0..j).map(|k| l[i][k] * l[j][k]).sum::<f64>()) / l[j][j];
        }
    }
    true
}
