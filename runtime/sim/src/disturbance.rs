//! Bounded disturbance torques w(t) [N m] added to the plant, beside friction.

use hinfgen_core::Rng;

/// One disturbance signal; a scenario sums a list of them.
#[derive(Debug, Clone, PartialEq)]
pub enum Signal<const N: usize> {
    /// The paper's constant T_d.
    Constant {
        /// Torque per joint [N m].
        value: [f64; N],
    },
    /// `value` from `t0` on, zero before.
    Step {
        /// Onset time [s].
        t0: f64,
        /// Torque per joint from `t0` on [N m].
        value: [f64; N],
    },
    /// amplitude · sin(2π f t + phase), per joint.
    Sinusoid {
        /// Amplitude per joint [N m].
        amplitude: [f64; N],
        /// Frequency f [Hz].
        frequency: f64,
        /// Phase at t = 0, shared by all joints [rad].
        phase: f64,
    },
    /// A linear chirp from f0 to f1 [Hz] over [0, t1], amplitude per joint.
    Chirp {
        /// Amplitude per joint [N m].
        amplitude: [f64; N],
        /// Frequency at t = 0 [Hz].
        f0: f64,
        /// Frequency at `t1`, held after it [Hz].
        f1: f64,
        /// Duration of the sweep [s].
        t1: f64,
    },
    /// A seeded random band-limited signal: a sum of sinusoids at random frequencies below
    /// `cutoff` [Hz] with random phases, scaled so that each joint's RMS is `rms`.
    Random(RandomSignal<N>),
    /// A measured time series, linearly interpolated and held at its ends.
    Series(Series<N>),
}

/// See [`Signal::Random`].
#[derive(Debug, Clone, PartialEq)]
pub struct RandomSignal<const N: usize> {
    /// (amplitude, angular frequency [rad/s], phase) per joint and component.
    components: Vec<[(f64, f64, f64); N]>,
}

/// Components of a random signal; more gives a flatter spectrum.
pub const RANDOM_COMPONENTS: usize = 32;

impl<const N: usize> RandomSignal<N> {
    /// Draw the components from `seed`, for an RMS of `rms` per joint [N m] below `cutoff` [Hz].
    pub fn new(seed: u64, rms: [f64; N], cutoff: f64) -> Self {
        let mut rng = Rng::new(seed);
        let a = (2.0 / RANDOM_COMPONENTS as f64).sqrt();
        let components = (0..RANDOM_COMPONENTS)
            .map(|_| {
                core::array::from_fn(|i| {
                    let f = rng.uniform(0.0, cutoff);
                    let phase = rng.uniform(0.0, 2.0 * std::f64::consts::PI);
                    (a * rms[i], 2.0 * std::f64::consts::PI * f, phase)
                })
            })
            .collect();
        RandomSignal { components }
    }
}

/// A sampled disturbance (t, w₁ … w_N), as read from a CSV file.
#[derive(Debug, Clone, PartialEq)]
pub struct Series<const N: usize> {
    /// Sample times, strictly increasing [s].
    pub t: Vec<f64>,
    /// Torque per joint at each sample time [N m].
    pub w: Vec<[f64; N]>,
}

/// Why a disturbance CSV file was rejected.
#[derive(Debug, thiserror::Error)]
pub enum SeriesError {
    /// The file could not be read.
    #[error("{path}: cannot read: {source}")]
    Read {
        /// The file.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// A row is malformed, or there are no data rows.
    #[error("{path}:{line}: {message}")]
    Bad {
        /// The file.
        path: String,
        /// 1-based line number; 0 when the whole file is at fault.
        line: usize,
        /// What is wrong.
        message: String,
    },
}

impl<const N: usize> Series<N> {
    /// Parse `t, w1, …, wN` rows (a header line is allowed; `#` starts a comment); `path` only
    /// labels errors (the study crate reads the file).
    pub fn parse_csv(text: &str, path: &str) -> Result<Self, SeriesError> {
        let bad = |line: usize, message: String| SeriesError::Bad { path: path.to_owned(), line, message };
        let (mut t, mut w) = (Vec::new(), Vec::new());
        for (k, raw) in text.lines().enumerate() {
            let line = raw.split('#').next().unwrap_or("").trim();
            if line.is_empty() {
                continue;
            }
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            let nums: Result<Vec<f64>, _> = cells.iter().map(|c| c.parse::<f64>()).collect();
            let Ok(nums) = nums else {
                if t.is_empty() && w.is_empty() {
                    continue; // header
                }
                return Err(bad(k + 1, format!("expected numbers t, w1..w{N}, got {line:?}")));
            };
            if nums.len() != N + 1 {
                return Err(bad(k + 1, format!("expected {} columns (t, w1..w{N}), got {}", N + 1, nums.len())));
            }
            if nums.iter().any(|x| !x.is_finite()) {
                return Err(bad(k + 1, "values must be finite".to_owned()));
            }
            if let Some(&last) = t.last()
                && nums[0] <= last
            {
                return Err(bad(k + 1, format!("time {} does not increase (previous {last})", nums[0])));
            }
            t.push(nums[0]);
            w.push(core::array::from_fn(|i| nums[i + 1]));
        }
        if t.is_empty() {
            return Err(bad(0, "no data rows".to_owned()));
        }
        Ok(Series { t, w })
    }

    fn at(&self, time: f64) -> [f64; N] {
        let k = self.t.partition_point(|&x| x <= time);
        if k == 0 {
            return self.w[0];
        }
        if k == self.t.len() {
            return self.w[k - 1];
        }
        let s = (time - self.t[k - 1]) / (self.t[k] - self.t[k - 1]);
        core::array::from_fn(|i| self.w[k - 1][i] + s * (self.w[k][i] - self.w[k - 1][i]))
    }
}

impl<const N: usize> Signal<N> {
    /// The signal at time `t` [s].
    pub fn at(&self, t: f64) -> [f64; N] {
        use std::f64::consts::PI;
        match self {
            Signal::Constant { value } => *value,
            Signal::Step { t0, value } => {
                if t >= *t0 {
                    *value
                } else {
                    [0.0; N]
                }
            }
            Signal::Sinusoid { amplitude, frequency, phase } => {
                let s = (2.0 * PI * frequency * t + phase).sin();
                core::array::from_fn(|i| amplitude[i] * s)
            }
            Signal::Chirp { amplitude, f0, f1, t1 } => {
                // phase φ(t) = 2π (f0 t + (f1 − f0) t² / (2 t1)), held at f1 after t1
                let tc = t.clamp(0.0, *t1);
                let phase = 2.0 * PI * (f0 * tc + (f1 - f0) * tc * tc / (2.0 * t1)) + 2.0 * PI * f1 * (t - tc);
                let s = phase.sin();
                core::array::from_fn(|i| amplitude[i] * s)
            }
            Signal::Random(r) => {
                core::array::from_fn(|i| r.components.iter().map(|c| c[i].0 * (c[i].1 * t + c[i].2).sin()).sum())
            }
            Signal::Series(s) => s.at(t),
        }
    }
}

/// The sum of all signals at time `t`.
pub fn total<const N: usize>(signals: &[Signal<N>], t: f64) -> [f64; N] {
    let mut w = [0.0; N];
    for s in signals {
        let v = s.at(t);
        for i in 0..N {
            w[i] += v[i];
        }
    }
    w
}
