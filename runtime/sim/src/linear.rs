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
/// How much looser each attempt's deflation tolerance is than the last one's (the first is ε).
const SCHUR_TOLERANCE_STEP: f64 = 16.0;

/// The eigenvalues of a square matrix, sorted by real part, largest first, then by imaginary part
/// (NaN if the Schur iteration converges on none of its attempts).
///
/// nalgebra's shifted QR iteration can cycle forever on exactly structured matrices (a
/// linearised loop's blocks of zeros, identities and repeated gains), and a defective eigenvalue
/// (a critically damped joint loop, repeated once per joint) may never let a subdiagonal entry
/// fall below ε relative. So each attempt is bounded, and a failed one is retried on a similar
/// matrix H A H, H a fixed Householder reflection (the same eigenvalues, off the cycle), with a
/// deflation tolerance 16 times looser (16ε, 256ε, 4096ε: still near round-off).
#[must_use]
pub fn sorted_eigenvalues(a: &DMatrix<f64>) -> Vec<C64> {
    let n = a.nrows();
    let mut m = a.clone();
    let mut eps = f64::EPSILON;
    for attempt in 0..SCHUR_ATTEMPTS {
        if let Some(schur) = nalgebra::Schur::try_new(m.clone(), eps, SCHUR_ITERATIONS * n.max(1)) {
            let mut poles: Vec<C64> = schur.complex_eigenvalues().iter().copied().collect();
            poles.sort_by(|x, y| y.re.total_cmp(&x.re).then(y.im.total_cmp(&x.im)));
            return poles;
        }
        let v = nalgebra::DVector::from_fn(n, |i, _| ((i + 2 + attempt) as f64).sin());
        let h = DMatrix::<f64>::identity(n, n) - (&v * v.transpose()) * (2.0 / v.norm_squared());
        m = &h * m * &h;
        eps *= SCHUR_TOLERANCE_STEP;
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Φ + Γ K of the UR5's computed-torque loop under its zero-order hold, frozen at t = 2 s: six
    /// critically damped joint loops (K_v = 2 √K_p), coupled, with nearly repeated defective
    /// eigenvalues. At the tolerance ε alone nalgebra's Schur iteration never deflates it.
    const CRITICALLY_DAMPED: [[f64; 12]; 12] = [
        [
            0.9998,
            -1.5202647527002986e-10,
            7.638533076490721e-14,
            7.638533358807464e-14,
            -1.940842537016014e-21,
            -2.887930288884476e-22,
            0.00196,
            3.010128817315707e-09,
            -1.5124298696983676e-12,
            -1.5124298622173558e-12,
            1.8324230211233182e-22,
            -5.877591610717294e-23,
        ],
        [
            1.8052787336494354e-22,
            0.9997999984855108,
            5.801441219909346e-14,
            5.801439741117206e-14,
            6.999557214661599e-22,
            -2.945785337304171e-22,
            4.320071134319713e-21,
            0.0019600299869322957,
            -1.1486869469968258e-12,
            -1.1486868927189212e-12,
            2.3214805658212654e-22,
            -2.482960386660732e-23,
        ],
        [
            -5.2914781614650507e-20,
            2.736129206274622e-09,
            0.999800000000138,
            1.3809735609850627e-13,
            -2.2629230433513385e-21,
            2.63052780825096e-21,
            -2.0122735070451878e-20,
            -5.417544115184138e-08,
            0.0019599999972656768,
            -2.7343230515310953e-12,
            -6.338313002419453e-22,
            5.467047712615154e-22,
        ],
        [
            3.80535089378492e-21,
            -1.2251391925355791e-09,
            -2.4145321976622935e-11,
            0.9997999999758547,
            3.1239158922289015e-22,
            -7.71135214878845e-23,
            4.168684060367376e-21,
            2.4257792393009782e-08,
            4.78077385688055e-10,
            0.001960000478077386,
            -2.1176700243419144e-22,
            -2.008991320704674e-22,
        ],
        [
            -2.0743651544534404e-20,
            7.36674526731353e-11,
            -7.436182268011852e-13,
            -7.436182258218033e-13,
            0.9998,
            6.11587541422435e-23,
            -1.420491135719209e-20,
            -1.4586178169650533e-09,
            1.4723641279726873e-11,
            1.472364127734966e-11,
            0.00196,
            -2.0632344420242542e-23,
        ],
        [
            4.7323320100487434e-20,
            -1.122702565752212e-10,
            1.2031894168445125e-11,
            1.2031894150869191e-11,
            -3.2420759104353254e-21,
            0.9998,
            1.9365817298780698e-20,
            2.2229548446781023e-09,
            -2.382315103668533e-10,
            -2.3823151037080503e-10,
            -4.748976343891389e-23,
            0.00196,
        ],
        [
            -0.19999999999999998,
            -3.040534112376883e-07,
            1.5277068739646024e-10,
            1.5277069178324388e-10,
            1.3898529025045626e-19,
            -1.2194004311133812e-19,
            0.96,
            4.500004307753597e-06,
            -2.261006904224641e-09,
            -2.261006894300669e-09,
            1.6843894558710465e-19,
            1.3055640997340872e-20,
        ],
        [
            7.543056058825357e-19,
            -0.20000302898301367,
            1.1602898460329533e-10,
            1.1602898325757174e-10,
            -4.525237997887362e-19,
            -1.0785432729603661e-19,
            3.1095246195945263e-18,
            0.9600448290862302,
            -1.7172343065167669e-09,
            -1.717234216871872e-09,
            -3.013646087118582e-20,
            -5.922557556405672e-21,
        ],
        [
            -4.218085350864718e-17,
            5.472266699266259e-06,
            -0.19999999972380586,
            2.761942709680212e-10,
            5.182182828373967e-19,
            1.324791279798843e-18,
            -1.5400889312436195e-17,
            -8.098979576712199e-05,
            0.9599999959123346,
            -4.0876656014481145e-09,
            -1.4240885631119144e-19,
            1.557867742609003e-19,
        ],
        [
            1.0830206821775223e-17,
            -2.4502820231905864e-06,
            -4.829064504546267e-08,
            -0.2000000482906451,
            4.667968319862488e-19,
            -7.201845636294226e-19,
            5.40439212376698e-18,
            3.62642830810441e-05,
            7.147015766175296e-07,
            0.9600007147015772,
            -1.352036170792704e-19,
            -3.686215043825956e-19,
        ],
        [
            -2.6637983396392562e-17,
            1.4733513074372331e-07,
            -1.4872364930669589e-09,
            -1.4872364922063734e-09,
            -0.19999999999999996,
            1.6315848703510026e-19,
            -1.415350006883388e-17,
            -2.1805666966179713e-06,
            2.2011101417093188e-08,
            2.2011101413067118e-08,
            0.96,
            -3.3048435301819076e-20,
        ],
        [
            2.6947379694625487e-17,
            -2.245408896239462e-07,
            2.4063788893924527e-08,
            2.4063788883733027e-08,
            -1.5574770169261274e-18,
            -0.20000000000000004,
            2.7123391139160418e-17,
            3.3232164587723776e-06,
            -3.5614409374667313e-07,
            -3.561440937458828e-07,
            1.637372027074655e-19,
            0.96,
        ],
    ];

    /// Its eigenvalues by LAPACK (numpy.linalg.eigvals).
    const LAPACK: [(f64, f64); 12] = [
        (0.9819024984394513, 0.0),
        (0.9778975015605483, 0.0),
        (0.9781599152548253, 0.0),
        (0.9816849140576506, 0.0),
        (0.9779014286229615, 0.0),
        (0.9818992802262075, 0.0),
        (0.977897501560514, 0.0),
        (0.9778975015605722, 0.0),
        (0.977897501560537, 0.0),
        (0.981902498439486, 0.0),
        (0.9819024984394294, 0.0),
        (0.9819024984394625, 0.0),
    ];

    #[test]
    fn eigenvalues_of_a_defective_sampled_loop_are_found() {
        let a = DMatrix::from_fn(12, 12, |i, j| CRITICALLY_DAMPED[i][j]);
        let poles = sorted_eigenvalues(&a);
        assert!(poles.iter().all(|p| p.re.is_finite() && p.im.is_finite()), "{poles:?}");
        // a defective double eigenvalue moves by about √ε under round-off
        for p in &poles {
            let near = LAPACK.iter().map(|&(re, im)| (p.re - re).hypot(p.im - im)).fold(f64::INFINITY, f64::min);
            assert!(near < 1e-6, "{p} is no eigenvalue of the loop");
        }
        let trace: f64 = (0..12).map(|i| a[(i, i)]).sum();
        let sum: f64 = poles.iter().map(|p| p.re).sum();
        assert!((sum - trace).abs() < 1e-12 * trace.abs(), "Σλ = {sum}, tr A = {trace}");
    }
}
