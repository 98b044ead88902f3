//! Reference trajectories: each gives q_ref, q̇_ref and q̈_ref consistently (tested).

/// Reference position [rad], velocity [rad/s] and acceleration [rad/s²] at one time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference<const N: usize> {
    /// q_ref [rad].
    pub q: [f64; N],
    /// q̇_ref [rad/s].
    pub qd: [f64; N],
    /// q̈_ref [rad/s²].
    pub qdd: [f64; N],
}

/// A joint-space reference. Before t = 0 it rests at its start; after its end it holds its last
/// point with zero velocity and acceleration.
#[derive(Debug, Clone, PartialEq)]
pub enum Trajectory<const N: usize> {
    /// The paper's cubic from `q0` to `qf` in `tf` seconds, at rest at both ends.
    Cubic {
        /// Start [rad].
        q0: [f64; N],
        /// End [rad].
        qf: [f64; N],
        /// Duration [s].
        tf: f64,
    },
    /// A quintic from `q0` to `qf` in `tf` seconds, with zero velocity and acceleration at both ends.
    Quintic {
        /// Start [rad].
        q0: [f64; N],
        /// End [rad].
        qf: [f64; N],
        /// Duration [s].
        tf: f64,
    },
    /// Quintic segments through `points` at strictly increasing `times`: velocities at interior
    /// points are the mean of the adjacent segment slopes, accelerations there are zero, and the
    /// ends are at rest, so the reference is twice continuously differentiable.
    ViaPoints {
        /// When each point is reached, strictly increasing [s].
        times: Vec<f64>,
        /// The points, one per time [rad].
        points: Vec<[f64; N]>,
    },
}

impl<const N: usize> core::fmt::Display for Trajectory<N> {
    /// One line, in degrees: `cubic from [..] to [..] deg in 1 s`, or the via points.
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let deg = |v: &[f64; N]| {
            // Rounded to 1e-9 deg, so that 10° read from a study prints as 10, not 10.000000000000002.
            let d: Vec<String> = v.iter().map(|x| format!("{}", (x.to_degrees() * 1e9).round() / 1e9)).collect();
            format!("[{}]", d.join(", "))
        };
        match self {
            Trajectory::Cubic { q0, qf, tf } => write!(f, "cubic from {} to {} deg in {tf} s", deg(q0), deg(qf)),
            Trajectory::Quintic { q0, qf, tf } => write!(f, "quintic from {} to {} deg in {tf} s", deg(q0), deg(qf)),
            Trajectory::ViaPoints { times, points } => {
                let via: Vec<String> = times.iter().zip(points).map(|(t, p)| format!("{} at {t} s", deg(p))).collect();
                write!(f, "via points {} (deg)", via.join(", "))
            }
        }
    }
}

/// Quintic Hermite basis with zero end accelerations: (value, d/dτ, d²/dτ²) of the weights of
/// p0, T·v0, T·v1 and p1.
fn hermite5(s: f64) -> [[f64; 4]; 3] {
    let (s2, s3, s4, s5) = (s * s, s * s * s, s * s * s * s, s * s * s * s * s);
    [
        [
            1.0 - 10.0 * s3 + 15.0 * s4 - 6.0 * s5,
            s - 6.0 * s3 + 8.0 * s4 - 3.0 * s5,
            -4.0 * s3 + 7.0 * s4 - 3.0 * s5,
            10.0 * s3 - 15.0 * s4 + 6.0 * s5,
        ],
        [
            -30.0 * s2 + 60.0 * s3 - 30.0 * s4,
            1.0 - 18.0 * s2 + 32.0 * s3 - 15.0 * s4,
            -12.0 * s2 + 28.0 * s3 - 15.0 * s4,
            30.0 * s2 - 60.0 * s3 + 30.0 * s4,
        ],
        [
            -60.0 * s + 180.0 * s2 - 120.0 * s3,
            -36.0 * s + 96.0 * s2 - 60.0 * s3,
            -24.0 * s + 84.0 * s2 - 60.0 * s3,
            60.0 * s - 180.0 * s2 + 120.0 * s3,
        ],
    ]
}

impl<const N: usize> Trajectory<N> {
    /// The times [s] where the reference's acceleration may jump (the segment ends). A
    /// fixed-step integrator keeps its order only if each is a whole number of steps.
    #[must_use]
    pub fn breakpoints(&self) -> Vec<f64> {
        match self {
            Trajectory::Cubic { tf, .. } | Trajectory::Quintic { tf, .. } => vec![*tf],
            Trajectory::ViaPoints { times, .. } => times.clone(),
        }
    }

    /// The first breakpoint that is not a whole number of steps h, if any.
    #[must_use]
    pub fn off_grid(&self, h: f64) -> Option<f64> {
        self.breakpoints().into_iter().find(|t| {
            let k = t / h;
            (k - k.round()).abs() > 1e-9 * k.abs().max(1.0)
        })
    }

    /// When the motion ends [s].
    pub fn end_time(&self) -> f64 {
        match self {
            Trajectory::Cubic { tf, .. } | Trajectory::Quintic { tf, .. } => *tf,
            Trajectory::ViaPoints { times, .. } => *times.last().unwrap_or(&0.0),
        }
    }

    /// The reference at time `t` [s]; where q̈_ref jumps (the cubic's ends) this is the limit
    /// from the right, the value of the interval that starts at `t`.
    pub fn at(&self, t: f64) -> Reference<N> {
        self.at_side(t, false)
    }

    /// The limit from the left at `t`: what a step that ends at `t` must see in its last stage,
    /// so that the cubic's acceleration jumps do not cost the integrator its order.
    pub fn at_left(&self, t: f64) -> Reference<N> {
        self.at_side(t, true)
    }

    fn at_side(&self, t: f64, left: bool) -> Reference<N> {
        match self {
            Trajectory::Cubic { q0, qf, tf } => {
                // s(τ) = 3τ² − 2τ³ on τ = t / t_f ∈ [0, 1]
                let tau = (t / tf).clamp(0.0, 1.0);
                let inside = if left { t > 0.0 && t <= *tf } else { t >= 0.0 && t < *tf };
                let (s, ds, dds) =
                    (3.0 * tau * tau - 2.0 * tau * tau * tau, 6.0 * tau - 6.0 * tau * tau, 6.0 - 12.0 * tau);
                blend(q0, qf, s, if inside { ds / tf } else { 0.0 }, if inside { dds / (tf * tf) } else { 0.0 })
            }
            Trajectory::Quintic { q0, qf, tf } => {
                let tau = (t / tf).clamp(0.0, 1.0);
                let h = hermite5(tau);
                blend(q0, qf, h[0][3], h[1][3] / tf, h[2][3] / (tf * tf))
            }
            Trajectory::ViaPoints { times, points } => via_points(times, points, t),
        }
    }
}

fn blend<const N: usize>(q0: &[f64; N], qf: &[f64; N], s: f64, ds: f64, dds: f64) -> Reference<N> {
    Reference {
        q: core::array::from_fn(|i| q0[i] + (qf[i] - q0[i]) * s),
        qd: core::array::from_fn(|i| (qf[i] - q0[i]) * ds),
        qdd: core::array::from_fn(|i| (qf[i] - q0[i]) * dds),
    }
}

fn via_points<const N: usize>(times: &[f64], points: &[[f64; N]], t: f64) -> Reference<N> {
    let k = times.len() - 1;
    if t <= times[0] || k == 0 {
        return Reference { q: points[0], qd: [0.0; N], qdd: [0.0; N] };
    }
    if t >= times[k] {
        return Reference { q: points[k], qd: [0.0; N], qdd: [0.0; N] };
    }
    let seg = times.partition_point(|&x| x <= t) - 1;
    let slope = |j: usize, i: usize| (points[j + 1][i] - points[j][i]) / (times[j + 1] - times[j]);
    let velocity = |j: usize, i: usize| {
        if j == 0 || j == k { 0.0 } else { 0.5 * (slope(j - 1, i) + slope(j, i)) }
    };
    let dur = times[seg + 1] - times[seg];
    let h = hermite5((t - times[seg]) / dur);
    let coef = |i: usize| [points[seg][i], dur * velocity(seg, i), dur * velocity(seg + 1, i), points[seg + 1][i]];
    let eval = |d: usize, i: usize| (0..4).map(|j| h[d][j] * coef(i)[j]).sum::<f64>();
    Reference {
        q: core::array::from_fn(|i| eval(0, i)),
        qd: core::array::from_fn(|i| eval(1, i) / dur),
        qdd: core::array::from_fn(|i| eval(2, i) / (dur * dur)),
    }
}
