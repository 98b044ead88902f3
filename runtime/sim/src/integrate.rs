//! Time integration of the closed loop's state: fixed-step classical RK4 and adaptive
//! Dormand–Prince 5(4). Both know only a rate function ẋ = f(t, x, stage); the closed loop
//! ([`crate::simulate`]) supplies it.

/// Where a rate evaluation sits in its step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Stage {
    /// The first stage, at the start of the step.
    First,
    /// A stage inside the step.
    Inner,
    /// A stage at the end of the step (node c = 1): it takes the reference's left limit there.
    End,
}

/// The integrated state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct X<const N: usize> {
    pub(crate) q: [f64; N],
    pub(crate) qd: [f64; N],
    /// Friction states (Dahl F_d, LuGre z).
    pub(crate) f: [f64; N],
    /// ∫|z|², ∫|w|², and the part r ∫|u|² of ∫|z|².
    pub(crate) jz: f64,
    pub(crate) jw: f64,
    pub(crate) jzu: f64,
    /// ∫ e_i².
    pub(crate) je: [f64; N],
}

impl<const N: usize> X<N> {
    pub(crate) fn axpy(&self, a: f64, d: &X<N>) -> X<N> {
        X {
            q: core::array::from_fn(|i| self.q[i] + a * d.q[i]),
            qd: core::array::from_fn(|i| self.qd[i] + a * d.qd[i]),
            f: core::array::from_fn(|i| self.f[i] + a * d.f[i]),
            jz: self.jz + a * d.jz,
            jw: self.jw + a * d.jw,
            jzu: self.jzu + a * d.jzu,
            je: core::array::from_fn(|i| self.je[i] + a * d.je[i]),
        }
    }

    /// self + Σ c_k d_k
    pub(crate) fn combine(&self, terms: &[(f64, &X<N>)]) -> X<N> {
        let mut out = *self;
        for (c, d) in terms {
            out = out.axpy(*c, d);
        }
        out
    }

    /// The states whose error Dormand–Prince controls (not the running integrals, which only
    /// accumulate the controlled ones).
    pub(crate) fn controlled(&self) -> impl Iterator<Item = f64> + '_ {
        self.q.iter().chain(&self.qd).chain(&self.f).copied()
    }
}

/// One classical RK4 step of ẋ = `rate(t, x, stage)` from (t, x) with step h.
pub(crate) fn rk4<const N: usize>(rate: impl Fn(f64, &X<N>, Stage) -> X<N>, t: f64, x: &X<N>, h: f64) -> X<N> {
    let k1 = rate(t, x, Stage::First);
    let k2 = rate(t + 0.5 * h, &x.axpy(0.5 * h, &k1), Stage::Inner);
    let k3 = rate(t + 0.5 * h, &x.axpy(0.5 * h, &k2), Stage::Inner);
    let k4 = rate(t + h, &x.axpy(h, &k3), Stage::End);
    x.combine(&[(h / 6.0, &k1), (h / 3.0, &k2), (h / 3.0, &k3), (h / 6.0, &k4)])
}

/// Dormand–Prince 5(4) tableau.
const DP_C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
/// The stages whose node is the end of the step (c = 1): they take the reference's left limit.
const DP_AT_END: [bool; 7] = [false, false, false, false, false, true, true];
const DP_A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0.0, 0.0],
    [9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0.0],
    [35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0],
];
/// 5th-order weights (= the last row of A, FSAL) minus the embedded 4th-order weights.
const DP_E: [f64; 7] = [
    35.0 / 384.0 - 5179.0 / 57600.0,
    0.0,
    500.0 / 1113.0 - 7571.0 / 16695.0,
    125.0 / 192.0 - 393.0 / 640.0,
    -2187.0 / 6784.0 + 92097.0 / 339200.0,
    11.0 / 84.0 - 187.0 / 2100.0,
    -1.0 / 40.0,
];

/// One Dormand–Prince attempt of ẋ = `rate(t, x, stage)` from (t, x) with step h: the
/// 5th-order solution and the error norm scaled by `atol + rtol |x|`.
pub(crate) fn dopri<const N: usize>(
    rate: impl Fn(f64, &X<N>, Stage) -> X<N>,
    t: f64,
    x: &X<N>,
    h: f64,
    rtol: f64,
    atol: f64,
) -> (X<N>, f64) {
    let mut k: [X<N>; 7] = [*x; 7];
    k[0] = rate(t, x, Stage::First);
    for s in 1..7 {
        let terms: Vec<(f64, &X<N>)> = (0..s).map(|j| (h * DP_A[s][j], &k[j])).collect();
        let xs = x.combine(&terms);
        k[s] = rate(t + DP_C[s] * h, &xs, if DP_AT_END[s] { Stage::End } else { Stage::Inner });
    }
    let terms: Vec<(f64, &X<N>)> = (0..6).map(|j| (h * DP_A[6][j], &k[j])).collect();
    let x5 = x.combine(&terms);
    let zero = X { q: [0.0; N], qd: [0.0; N], f: [0.0; N], jz: 0.0, jw: 0.0, jzu: 0.0, je: [0.0; N] };
    let eterms: Vec<(f64, &X<N>)> = (0..7).map(|j| (h * DP_E[j], &k[j])).collect();
    let err = zero.combine(&eterms);
    let (mut acc, mut count) = (0.0, 0.0);
    for ((e, a), b) in err.controlled().zip(x.controlled()).zip(x5.controlled()) {
        let sc = atol + rtol * a.abs().max(b.abs());
        acc += (e / sc) * (e / sc);
        count += 1.0;
    }
    (x5, (acc / count).sqrt())
}
