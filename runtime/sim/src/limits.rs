//! Joint limits: the position range and velocity limit of each joint (the arm's `Q_MIN`,
//! `Q_MAX`, `QD_MAX`; ±∞ where the arm gives none), the checks that name a joint and its range,
//! and hard stops, which model the position limits in the plant as stiff spring–dampers.

use crate::arm::Arm;
use crate::trajectory::Trajectory;

/// Each joint's position range [rad, m for a prismatic joint] and velocity limit, and its name.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits<const N: usize> {
    /// Lower position limits; −∞ where none.
    pub lower: [f64; N],
    /// Upper position limits; +∞ where none.
    pub upper: [f64; N],
    /// Velocity limits; +∞ where none.
    pub velocity: [f64; N],
    /// The joints' names, for messages.
    pub names: [&'static str; N],
}

impl<const N: usize> Limits<N> {
    /// The arm's limits, as its generated constants give them.
    #[must_use]
    pub fn of<A: Arm<N>>() -> Self {
        Limits { lower: A::Q_MIN, upper: A::Q_MAX, velocity: A::QD_MAX, names: A::JOINTS }
    }

    /// No limits (every range infinite).
    #[must_use]
    pub fn none(names: [&'static str; N]) -> Self {
        Limits { lower: [f64::NEG_INFINITY; N], upper: [f64::INFINITY; N], velocity: [f64::INFINITY; N], names }
    }

    /// Joint `i`'s range in words: `joint 2 (panda_joint2)'s range [-1.7628, 1.7628]`.
    #[must_use]
    pub fn range_text(&self, i: usize) -> String {
        format!("joint {} ({})'s range [{}, {}]", i + 1, self.names[i], self.lower[i], self.upper[i])
    }

    /// Whether `x` lies in joint `i`'s range.
    #[must_use]
    pub fn contains(&self, i: usize, x: f64) -> bool {
        x >= self.lower[i] && x <= self.upper[i]
    }

    /// The first joint of `q` outside its range, as a message: `q = 3.5 is outside joint 1
    /// (shoulder)'s range [-3, 3] [rad or m]`.
    pub fn check(&self, q: &[f64; N]) -> Result<(), String> {
        match (0..N).find(|&i| !self.contains(i, q[i])) {
            None => Ok(()),
            Some(i) => Err(format!("q = {} is outside {} [rad or m]", q[i], self.range_text(i))),
        }
    }

    /// Where `trajectory` leaves the range: its breakpoints and 2000 points between 0 and its
    /// end, the first (time [s], joint, position) outside; `None` if it stays inside.
    #[must_use]
    pub fn leaves(&self, trajectory: &Trajectory<N>) -> Option<(f64, usize, f64)> {
        sample_times(trajectory).into_iter().find_map(|t| {
            let q = trajectory.at(t).q;
            (0..N).find(|&i| !self.contains(i, q[i])).map(|i| (t, i, q[i]))
        })
    }

    /// Where `trajectory` moves faster than the velocity limit, at the same times as
    /// [`Limits::leaves`]: the first (time [s], joint, velocity); `None` if it stays within.
    #[must_use]
    pub fn too_fast(&self, trajectory: &Trajectory<N>) -> Option<(f64, usize, f64)> {
        sample_times(trajectory).into_iter().find_map(|t| {
            let qd = trajectory.at(t).qd;
            (0..N).find(|&i| qd[i].abs() > self.velocity[i]).map(|i| (t, i, qd[i]))
        })
    }

    /// The first joint of `qd` over its velocity limit, as a message.
    pub fn check_velocity(&self, qd: &[f64; N]) -> Result<(), String> {
        match (0..N).find(|&i| qd[i].abs() > self.velocity[i]) {
            None => Ok(()),
            Some(i) => Err(format!(
                "qd = {} is over joint {} ({})'s velocity limit {} [rad/s or m/s]",
                qd[i],
                i + 1,
                self.names[i],
                self.velocity[i]
            )),
        }
    }

    /// Whether any joint has a finite position limit.
    #[must_use]
    pub fn any_position(&self) -> bool {
        self.lower.iter().chain(&self.upper).any(|x| x.is_finite())
    }

    /// A starting configuration inside the range: 0 where 0 lies at least a tenth of the range
    /// from both ends, else the nearest such point.
    #[must_use]
    pub fn inside(&self) -> [f64; N] {
        core::array::from_fn(|i| {
            let (lo, hi) = (self.lower[i], self.upper[i]);
            if lo.is_finite() && hi.is_finite() {
                let margin = 0.1 * (hi - lo);
                0.0_f64.clamp(lo + margin, hi - margin)
            } else {
                0.0_f64.clamp(lo, hi)
            }
        })
    }

    /// A move of up to `step` from `q0` that stays inside the range: `q0 + step` where that
    /// keeps a tenth of the range from the upper end, else `q0 − step` kept as far from the ends.
    #[must_use]
    pub fn move_from(&self, q0: &[f64; N], step: f64) -> [f64; N] {
        core::array::from_fn(|i| {
            let (lo, hi) = (self.lower[i], self.upper[i]);
            let margin = if lo.is_finite() && hi.is_finite() { 0.1 * (hi - lo) } else { 0.0 };
            let up = q0[i] + step;
            if up <= hi - margin { up } else { (q0[i] - step).max(lo + margin).min(q0[i]) }
        })
    }
}

/// The times at which [`Limits::leaves`] and [`Limits::too_fast`] look at a reference: 2001
/// evenly spaced from 0 to its end, and its breakpoints, in order.
fn sample_times<const N: usize>(trajectory: &Trajectory<N>) -> Vec<f64> {
    let end = trajectory.end_time();
    let mut times: Vec<f64> = (0..=2000).map(|k| end * f64::from(k) / 2000.0).collect();
    times.extend(trajectory.breakpoints());
    times.sort_by(f64::total_cmp);
    times
}

/// The position limits as hard stops in the plant: beyond a limit, joint i feels
/// τ = −k_i (q − q_lim) − c_i q̇ (a stiff spring and a damper), and nothing inside the range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HardStops<const N: usize> {
    /// Stiffness k_i [N m/rad or N/m].
    pub stiffness: [f64; N],
    /// Damping c_i [N m s/rad or N s/m].
    pub damping: [f64; N],
}

/// The stops' stiffness: the torque at one degree of penetration, in units of the joint's
/// effort limit (where it has none, 100 N m) — a stop holds the full effort within a degree.
pub const STOP_PENETRATION: f64 = std::f64::consts::PI / 180.0;

impl<const N: usize> HardStops<N> {
    /// Stops for arm `A` near configuration `q`: k_i = effort_i / 1° (100 N m where the effort is
    /// unlimited), and c_i = 2 √(k_i M_ii(q)), critical damping of the joint alone.
    #[must_use]
    pub fn for_arm<A: Arm<N>>(q: &[f64; N]) -> Self {
        let m = A::mass_matrix(q);
        let stiffness: [f64; N] = core::array::from_fn(|i| {
            let e = A::EFFORT[i];
            (if e.is_finite() { e } else { 100.0 }) / STOP_PENETRATION
        });
        HardStops { stiffness, damping: core::array::from_fn(|i| 2.0 * (stiffness[i] * m[i][i]).sqrt()) }
    }

    /// The stops' torque on each joint at (q, q̇).
    #[must_use]
    pub fn torque(&self, limits: &Limits<N>, q: &[f64; N], qd: &[f64; N]) -> [f64; N] {
        core::array::from_fn(|i| {
            let below = q[i] - limits.lower[i];
            let above = q[i] - limits.upper[i];
            if below < 0.0 {
                -self.stiffness[i] * below - self.damping[i] * qd[i].min(0.0)
            } else if above > 0.0 {
                -self.stiffness[i] * above - self.damping[i] * qd[i].max(0.0)
            } else {
                0.0
            }
        })
    }
}
