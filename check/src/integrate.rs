//! Fixed-step integration of the arm's rigid-body dynamics.

use hinfgen_generated::Arm;

/// State of an arm: joint angles [rad] and velocities [rad/s].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State<const N: usize> {
    /// Joint angles [rad].
    pub q: [f64; N],
    /// Joint velocities [rad/s].
    pub qd: [f64; N],
}

fn axpy<const N: usize>(x: &[f64; N], a: f64, y: &[f64; N]) -> [f64; N] {
    core::array::from_fn(|i| x[i] + a * y[i])
}

/// One classical Runge–Kutta (RK4) step of q̈ = forward_dynamics(q, q̇, τ) with τ held constant
/// over the step, for a plant with parameters `p`.
pub fn rk4_step<A: Arm<N>, const N: usize>(s: &State<N>, tau: &[f64; N], p: &A::Params, h: f64) -> State<N> {
    let f = |q: &[f64; N], qd: &[f64; N]| A::forward_dynamics_param(q, qd, tau, p);
    let k1v = s.qd;
    let k1a = f(&s.q, &s.qd);
    let (q2, v2) = (axpy(&s.q, 0.5 * h, &k1v), axpy(&s.qd, 0.5 * h, &k1a));
    let k2a = f(&q2, &v2);
    let (q3, v3) = (axpy(&s.q, 0.5 * h, &v2), axpy(&s.qd, 0.5 * h, &k2a));
    let k3a = f(&q3, &v3);
    let (q4, v4) = (axpy(&s.q, h, &v3), axpy(&s.qd, h, &k3a));
    let k4a = f(&q4, &v4);
    State {
        q: core::array::from_fn(|i| s.q[i] + h / 6.0 * (k1v[i] + 2.0 * v2[i] + 2.0 * v3[i] + v4[i])),
        qd: core::array::from_fn(|i| s.qd[i] + h / 6.0 * (k1a[i] + 2.0 * k2a[i] + 2.0 * k3a[i] + k4a[i])),
    }
}
