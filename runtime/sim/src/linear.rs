//! Linear time-invariant analysis of a frozen closed loop: frequency responses and their largest
//! singular value, the H∞ norm by a refined frequency sweep, poles, loop-at-a-time disk margins
//! and classical margins, and the zero-order-hold discretisation of a plant under sampled state
//! feedback. Matrix functions only: [`crate::analysis`] builds the systems from an arm.
//!
//! Conventions (those of MATLAB's Robust Control Toolbox and python-control): a loop transfer
//! L is closed by negative feedback, S = 1/(1 + L); the balanced disk margin is
//! α = 1/‖S − ½‖∞, whose gain range is [(2 − α)/(2 + α), (2 + α)/(2 − α)] and phase margin
//! 2 atan(α/2) (Seiler, Packard and Gahinet, "An introduction to disk margins", 2020).

use nalgebra::{Complex, DMatrix};

/// A complex number in double precision.
pub type C64 = Complex<f64>;

/// ẋ = A x + B w, z = C x (continuous, `dt = None`), or x⁺ = A x + B w, z = C x sampled with
/// period `dt` [s].
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpace {
    /// State matrix.
    pub a: DMatrix<f64>,
    /// Input matrix.
    pub b: DMatrix<f64>,
    /// Output matrix.
    pub c: DMatrix<f64>,
    /// The sampling period of a discrete-time system [s]; `None` for continuous time.
    pub dt: Option<f64>,
}

/// Points per decade of every frequency sweep, before refinement.
pub const PER_DECADE: usize = 40;

/// Golden-section steps of the refinement around a sweep's largest value (the bracket shrinks
/// by 0.618 each: 60 steps reach round-off from a grid interval of 1/40 decade).
const GOLDEN_STEPS: usize = 60;

impl StateSpace {
    /// The point of the complex plane where the transfer function is evaluated at frequency ω
    /// [rad/s]: jω, or e^{jωT} for a discrete system.
    #[must_use]
    pub fn point(&self, omega: f64) -> C64 {
        match self.dt {
            None => C64::new(0.0, omega),
            Some(t) => C64::from_polar(1.0, omega * t),
        }
    }

    /// C (s I − A)⁻¹ B at s = [`StateSpace::point`](ω); `None` where s I − A is singular (ω on a pole).
    #[must_use]
    pub fn response(&self, omega: f64) -> Option<DMatrix<C64>> {
        let n = self.a.nrows();
        let s = self.point(omega);
        let m = DMatrix::<C64>::from_fn(n, n, |i, j| if i == j { s } else { C64::new(0.0, 0.0) } - self.a[(i, j)]);
        let x = m.lu().solve(&self.b.map(|v| C64::new(v, 0.0)))?;
        Some(self.c.map(|v| C64::new(v, 0.0)) * x)
    }

    /// The largest singular value of the response at ω (infinite on a pole).
    #[must_use]
    pub fn sigma_max(&self, omega: f64) -> f64 {
        self.response(omega).map_or(f64::INFINITY, |h| h.singular_values().max())
    }

    /// The poles, their stability and the sweep's band, from one eigen decomposition of A.
    /// Systems that share A (one closed loop seen from several inputs and outputs) share it.
    #[must_use]
    pub fn spectrum(&self) -> Spectrum {
        Spectrum::of(&self.a, self.dt)
    }

    /// The H∞ norm: the largest σ_max over frequency, and where [rad/s] (ω = 0 included). `None`
    /// if the system is not stable (the norm is then infinite).
    #[must_use]
    pub fn hinf_norm(&self) -> Option<(f64, f64)> {
        self.hinf_norm_in(&self.spectrum())
    }

    /// [`StateSpace::hinf_norm`] with the spectrum of A already at hand.
    #[must_use]
    pub fn hinf_norm_in(&self, spectrum: &Spectrum) -> Option<(f64, f64)> {
        if !spectrum.stable {
            return None;
        }
        Some(peak(&|w| self.sigma_max(w), &spectrum.grid(), true))
    }
}

/// What the sweeps of a system need from its state matrix's eigenvalues.
#[derive(Debug, Clone, PartialEq)]
pub struct Spectrum {
    /// The eigenvalues, sorted by real part, largest first, then by imaginary part.
    pub poles: Vec<C64>,
    /// Every pole in the open left half-plane (continuous) or the open unit disc (discrete).
    pub stable: bool,
    /// The frequency band a sweep covers [rad/s]: three decades below the slowest pole and three
    /// above the fastest (for a discrete system, the poles' continuous equivalents ln z / T, and
    /// no farther than the Nyquist frequency π/T).
    pub band: (f64, f64),
    /// The sampling period [s]; `None` for continuous time.
    pub dt: Option<f64>,
}

impl Spectrum {
    /// The spectrum of state matrix `a` with sampling period `dt` (`None`: continuous).
    #[must_use]
    pub fn of(a: &DMatrix<f64>, dt: Option<f64>) -> Spectrum {
        let poles = sorted_eigenvalues(a);
        let stable = match dt {
            None => poles.iter().all(|p| p.re < 0.0),
            Some(_) => poles.iter().all(|p| p.norm() < 1.0),
        };
        let rates: Vec<f64> = poles
            .iter()
            .map(|p| match dt {
                None => p.norm(),
                Some(t) => p.ln().norm() / t,
            })
            .filter(|r| r.is_finite() && *r > 0.0)
            .collect();
        let lo = rates.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = rates.iter().copied().fold(0.0, f64::max);
        let (lo, hi) = if rates.is_empty() { (1e-3, 1e3) } else { (lo * 1e-3, hi * 1e3) };
        let band = match dt {
            None => (lo, hi),
            Some(t) => (lo.min(0.1 * std::f64::consts::PI / t), hi.min(std::f64::consts::PI / t)),
        };
        Spectrum { poles, stable, band, dt }
    }

    /// The log-spaced frequencies of a sweep over [`Spectrum::band`] [rad/s], [`PER_DECADE`]
    /// per decade, both ends included.
    #[must_use]
    pub fn grid(&self) -> Vec<f64> {
        let grid = log_grid(self.band.0, self.band.1);
        match self.dt {
            // powf may round the last point past the Nyquist frequency.
            Some(t) => grid.into_iter().map(|w| w.min(std::f64::consts::PI / t)).collect(),
            None => grid,
        }
    }
}

/// `count`-per-decade log-spaced frequencies from `lo` to `hi`, both included.
#[must_use]
pub fn log_grid(lo: f64, hi: f64) -> Vec<f64> {
    let decades = (hi / lo).log10().max(0.0);
    let count = ((decades * PER_DECADE as f64).ceil() as usize).max(1);
    (0..=count).map(|k| lo * 10f64.powf(decades * k as f64 / count as f64)).collect()
}

/// The largest value of `f` over the frequencies `grid` (and ω = 0 when `with_zero`), refined by
/// golden-section search on log ω between the neighbours of the largest grid point: (value, ω).
pub fn peak(f: &dyn Fn(f64) -> f64, grid: &[f64], with_zero: bool) -> (f64, f64) {
    let mut best = if with_zero { (f(0.0), 0.0) } else { (f64::NEG_INFINITY, grid[0]) };
    let mut at = None;
    for (k, w) in grid.iter().enumerate() {
        let v = f(*w);
        if v > best.0 {
            best = (v, *w);
            at = Some(k);
        }
    }
    if let Some(k) = at {
        let last = grid.len() - 1;
        let (mut a, mut b) = (grid[k.saturating_sub(1)].ln(), grid[(k + 1).min(last)].ln());
        let ratio = 0.5 * (5f64.sqrt() - 1.0);
        for _ in 0..GOLDEN_STEPS {
            let c = b - ratio * (b - a);
            let d = a + ratio * (b - a);
            if f(c.exp()) > f(d.exp()) {
                b = d;
            } else {
                a = c;
            }
        }
        let w = (0.5 * (a + b)).exp();
        let v = f(w);
        if v > best.0 {
            best = (v, w);
        }
    }
    best
}

/// Schur iterations per row of the matrix before an attempt of [`sorted_eigenvalues`] gives up.
const SCHUR_ITERATIONS: usize = 1000;
/// Attempts of [`sorted_eigenvalues`], each on a matrix similar to the last.
const SCHUR_ATTEMPTS: usize = 4;

/// The eigenvalues of a square matrix, sorted by real part, largest first, then by imaginary part
/// (NaN if the Schur iteration converges on none of its attempts).
///
/// nalgebra's shifted QR iteration can cycle forever on exactly structured matrices (a
/// linearised loop's blocks of zeros, identities and repeated gains), so each attempt is
/// bounded, and a failed one is retried on a similar matrix H A H, H a fixed Householder
/// reflection: the same eigenvalues, off the cycle.
#[must_use]
pub fn sorted_eigenvalues(a: &DMatrix<f64>) -> Vec<C64> {
    let n = a.nrows();
    let mut m = a.clone();
    for attempt in 0..SCHUR_ATTEMPTS {
        if let Some(schur) = nalgebra::Schur::try_new(m.clone(), f64::EPSILON, SCHUR_ITERATIONS * n.max(1)) {
            let mut poles: Vec<C64> = schur.complex_eigenvalues().iter().copied().collect();
            poles.sort_by(|x, y| y.re.total_cmp(&x.re).then(y.im.total_cmp(&x.im)));
            return poles;
        }
        let v = nalgebra::DVector::from_fn(n, |i, _| ((i + 2 + attempt) as f64).sin());
        let h = DMatrix::<f64>::identity(n, n) - (&v * v.transpose()) * (2.0 / v.norm_squared());
        m = &h * m * &h;
    }
    vec![C64::new(f64::NAN, f64::NAN); n]
}

/// A plant ẋ = A x + B τ under the state feedback τ = K x (continuous), or the same plant held
/// by a zero-order hold between samples of period `dt`, x⁺ = Φ x + Γ τ, τ = K x (discrete).
#[derive(Debug, Clone, PartialEq)]
pub struct Loop {
    /// The plant's state matrix (A, or Φ when sampled).
    pub a: DMatrix<f64>,
    /// The plant's input matrix (B, or Γ when sampled).
    pub b: DMatrix<f64>,
    /// The feedback gain: τ = K x.
    pub k: DMatrix<f64>,
    /// The sampling period [s]; `None` for the continuous loop.
    pub dt: Option<f64>,
}

/// A disk margin and the classical margins of one loop broken at one plant input, the other
/// loops closed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Margins {
    /// The balanced disk margin α = 1/‖S − ½‖∞ (0 when the closed loop is unstable).
    pub alpha: f64,
    /// The gain range the disk margin guarantees: [(2 − α)/(2 + α), (2 + α)/(2 − α)]
    /// (upper infinite for α ≥ 2).
    pub gain: (f64, f64),
    /// The phase margin the disk margin guarantees, 2 atan(α/2) [deg].
    pub phase_deg: f64,
    /// The frequency of the disk margin's peak |S − ½| [rad/s].
    pub omega: f64,
    /// The classical phase margin at the gain crossover with the smallest one [deg]; `None` if
    /// |L| never crosses 1 in the band.
    pub classical_phase_deg: Option<f64>,
    /// The gain crossover frequency of that phase margin [rad/s].
    pub crossover: Option<f64>,
}

impl Loop {
    /// The closed loop's state matrix A + B K.
    #[must_use]
    pub fn closed(&self) -> DMatrix<f64> {
        &self.a + &self.b * &self.k
    }

    /// The closed loop with input `input` and output `output` (ẋ = (A + B K) x + input w, z = output x).
    #[must_use]
    pub fn system(&self, input: DMatrix<f64>, output: DMatrix<f64>) -> StateSpace {
        StateSpace { a: self.closed(), b: input, c: output, dt: self.dt }
    }

    /// The loop transfer L_j broken at plant input `j`, the other inputs' loops closed:
    /// L_j = −K_j (s I − A − B K₋ⱼ)⁻¹ B e_j, where K₋ⱼ is K with row j zeroed.
    #[must_use]
    pub fn broken_at(&self, j: usize) -> StateSpace {
        let mut others = self.k.clone();
        others.row_mut(j).fill(0.0);
        StateSpace {
            a: &self.a + &self.b * others,
            b: self.b.columns(j, 1).into_owned(),
            c: -self.k.rows(j, 1).into_owned(),
            dt: self.dt,
        }
    }

    /// The spectrum of the closed loop A + B K, which every margin's sweep reads.
    #[must_use]
    pub fn spectrum(&self) -> Spectrum {
        Spectrum::of(&self.closed(), self.dt)
    }

    /// The margins of every plant input's loop, from one spectrum of the closed loop.
    #[must_use]
    pub fn all_margins(&self, closed: &Spectrum) -> Vec<Margins> {
        (0..self.b.ncols()).map(|j| self.margins(j, closed)).collect()
    }

    /// The margins of the loop broken at plant input `j`, swept over the band of the closed
    /// loop's spectrum `closed` ([`Loop::spectrum`]).
    #[must_use]
    pub fn margins(&self, j: usize, closed: &Spectrum) -> Margins {
        let open = self.broken_at(j);
        let grid = closed.grid();
        let l = |w: f64| open.response(w).map(|h| h[(0, 0)]);
        let distance = |w: f64| match l(w) {
            // |S − ½| = |1 − L| / (2 |1 + L|); on an open-loop pole L is infinite and S − ½ = −½.
            Some(v) => (C64::new(1.0, 0.0) - v).norm() / (2.0 * (C64::new(1.0, 0.0) + v).norm()),
            None => 0.5,
        };
        let (alpha, omega) = if closed.stable {
            let (worst, at) = peak(&distance, &grid, true);
            (1.0 / worst, at)
        } else {
            (0.0, f64::NAN)
        };
        let gain = if alpha >= 2.0 {
            (0.0, f64::INFINITY)
        } else {
            ((2.0 - alpha) / (2.0 + alpha), (2.0 + alpha) / (2.0 - alpha))
        };
        let (classical_phase_deg, crossover) = match phase_margin(&l, &grid) {
            Some((pm, w)) => (Some(pm), Some(w)),
            None => (None, None),
        };
        Margins {
            alpha,
            gain,
            phase_deg: (2.0 * (alpha / 2.0).atan()).to_degrees(),
            omega,
            classical_phase_deg,
            crossover,
        }
    }

    /// The same plant under the same feedback, sampled with period `dt` [s] through a zero-order
    /// hold: Φ = e^{A T}, Γ = ∫₀ᵀ e^{A s} ds B, from the exponential of [[A, B], [0, 0]] T (Van Loan).
    #[must_use]
    pub fn sampled(&self, dt: f64) -> Loop {
        let (n, m) = (self.a.nrows(), self.b.ncols());
        let mut big = DMatrix::<f64>::zeros(n + m, n + m);
        big.view_mut((0, 0), (n, n)).copy_from(&(&self.a * dt));
        big.view_mut((0, n), (n, m)).copy_from(&(&self.b * dt));
        let e = big.exp();
        Loop {
            a: e.view((0, 0), (n, n)).into_owned(),
            b: e.view((0, n), (n, m)).into_owned(),
            k: self.k.clone(),
            dt: Some(dt),
        }
    }
}

/// The smallest classical phase margin over the gain crossovers of L in the grid (|L| = 1,
/// located by bisection on log ω), with its frequency: 180° + ∠L, wrapped to (−180°, 180°].
fn phase_margin(l: &dyn Fn(f64) -> Option<C64>, grid: &[f64]) -> Option<(f64, f64)> {
    let excess = |w: f64| l(w).map_or(f64::INFINITY, |v| v.norm().ln());
    let mut best: Option<(f64, f64)> = None;
    for pair in grid.windows(2) {
        let (fa, fb) = (excess(pair[0]), excess(pair[1]));
        if !(fa.is_finite() && fb.is_finite()) || fa.signum() == fb.signum() {
            continue;
        }
        let (mut a, mut b, mut fa) = (pair[0].ln(), pair[1].ln(), fa);
        for _ in 0..60 {
            let c = 0.5 * (a + b);
            let fc = excess(c.exp());
            if fc.signum() == fa.signum() {
                a = c;
                fa = fc;
            } else {
                b = c;
            }
        }
        let w = (0.5 * (a + b)).exp();
        let Some(v) = l(w) else { continue };
        let mut pm = 180.0 + v.arg().to_degrees();
        if pm > 180.0 {
            pm -= 360.0;
        }
        if best.is_none_or(|(p, _)| pm.abs() < p.abs()) {
            best = Some((pm, w));
        }
    }
    best
}
