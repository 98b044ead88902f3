//! The controller design the laws run with: the gains and weights the generated control laws
//! take at run time, with what the H∞ certificate of that design states. It is data, not code:
//! the study crate reads it from the arm's IR, so a change to an arm file's `[controller]` or
//! `[hinf]` needs a derivation and no compile; [`ControllerDesign::compiled`] gives the design
//! the generated crate was built with.

use nalgebra::{DMatrix, DVector, SymmetricEigen};

use crate::arm::{Arm, Design};
use crate::payload::{Payload, attach_to};

/// Where a design came from, for reports.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum DesignSource {
    /// The generated crate's `DESIGN` constants.
    Compiled,
    /// A redesign of another design with other gains or weights: P solved here, β* estimated
    /// by [`ControllerDesign::redesigned`].
    Redesigned {
        /// What it redesigns.
        of: Box<DesignSource>,
        /// How β* was estimated, for reports.
        beta_method: String,
    },
    /// An IR file.
    Ir {
        /// The IR file, as given.
        path: String,
        /// The IR's `input_hash`: the arm file (and URDF) it was derived from.
        input_hash: String,
        /// The IR's `model_hash`, equal to the compiled arm's `MODEL_HASH`.
        model_hash: String,
        /// SHA-256 of the URDF, for URDF arms.
        urdf_sha256: Option<String>,
    },
}

/// A controller design and its certificate.
#[derive(Debug, Clone, PartialEq)]
pub struct ControllerDesign<const N: usize> {
    /// K_p, K_v, P₂₁, P₂₂ and the designed r, as the generated laws take them.
    pub gains: Design<N>,
    /// The performance weight W (2n × 2n, rows) of z = [W x; √r u].
    pub w: Vec<Vec<f64>>,
    /// The Lyapunov weight Q (2n × 2n, rows); `None` where the source does not record it.
    pub q: Option<Vec<Vec<f64>>>,
    /// The Lyapunov matrix P (2n × 2n, rows); `None` where the source does not record it whole.
    pub p: Option<Vec<Vec<f64>>>,
    /// β* of the certificate.
    pub beta_star: f64,
    /// Where β* is attained [rad or m]; empty where the source does not record it.
    pub maximiser: Vec<f64>,
    /// The longest stable zero-order-hold control period of the designed loop [s].
    pub max_control_period: f64,
    /// Configurations where the designed loop is fastest or its period is limited [rad or m],
    /// at which [`crate::analysis::fastest_rate`] checks an integrator step.
    pub fast_at: Vec<[f64; N]>,
    /// A payload the controller knows, rigidly attached to the last link of its model: the laws
    /// then run on the arm's `_param` functions with it attached (see
    /// [`ControllerDesign::with_payload`]); `None` for the arm's own model.
    pub payload: Option<Payload>,
    /// Where the design came from.
    pub source: DesignSource,
}

impl<const N: usize> ControllerDesign<N> {
    /// The design arm `A`'s generated code was built with.
    #[must_use]
    pub fn compiled<A: Arm<N>>() -> Self {
        let w = (0..2 * N).map(|i| (0..2 * N).map(|j| A::performance_weight(i, j)).collect()).collect();
        ControllerDesign {
            gains: A::DESIGN,
            w,
            q: None,
            p: None,
            beta_star: A::BETA_STAR,
            maximiser: A::BETA_STAR_AT.to_vec(),
            max_control_period: A::MAX_CONTROL_PERIOD,
            fast_at: vec![A::MAX_CONTROL_PERIOD_AT],
            payload: None,
            source: DesignSource::Compiled,
        }
    }

    /// The parameters of the controller's model when it knows a payload (the nominal ones with
    /// the payload attached); `None` for the arm's own model.
    #[must_use]
    pub fn model<A: Arm<N>>(&self) -> Option<A::Params> {
        self.payload.as_ref().map(|p| {
            attach_to(&A::NOMINAL, N, p)
                .unwrap_or_else(|(field, m)| panic!("a checked payload no longer attaches: {field}: {m}"))
        })
    }

    /// M(q) of the controller's model (with its known payload, if any).
    #[must_use]
    pub fn mass_matrix<A: Arm<N>>(&self, q: &[f64; N]) -> [[f64; N]; N] {
        match self.model::<A>() {
            Some(m) => A::mass_matrix_param(q, &m),
            None => A::mass_matrix(q),
        }
    }

    /// Inverse dynamics M(q) q̈ + C(q, q̇) q̇ + G(q) of the controller's model.
    #[must_use]
    pub fn inverse_dynamics<A: Arm<N>>(&self, q: &[f64; N], qd: &[f64; N], qdd: &[f64; N]) -> [f64; N] {
        match self.model::<A>() {
            Some(m) => A::inverse_dynamics_param(q, qd, qdd, &m),
            None => A::inverse_dynamics(q, qd, qdd),
        }
    }

    /// The designed control weight r.
    #[must_use]
    pub fn r(&self) -> f64 {
        self.gains.r
    }

    /// The gains with another control weight `r`.
    #[must_use]
    pub fn at_weight(&self, r: f64) -> Design<N> {
        Design { r, ..self.gains }
    }

    /// γ* of the H∞ law at control weight r: (1/r + 1/β*)^(-1/2).
    #[must_use]
    pub fn gamma_star_at(&self, r: f64) -> f64 {
        libm::pow(1.0 / r + 1.0 / self.beta_star, -0.5)
    }

    /// γ_ctc* = √β*: the certificate's bound for computed torque alone.
    #[must_use]
    pub fn gamma_ctc_star(&self) -> f64 {
        self.beta_star.sqrt()
    }

    /// |W x|² with x = [e; ė], summed row by row as the generated `weighted_error_sq` does.
    #[must_use]
    pub fn weighted_error_sq(&self, e: &[f64; N], ed: &[f64; N]) -> f64 {
        // x = [e; ė], read in place (this runs at every integrator stage: no allocation).
        self.w
            .iter()
            .map(|row| {
                let wx: f64 = row.iter().zip(e.iter().chain(ed)).map(|(w, x)| w * x).sum();
                wx * wx
            })
            .sum()
    }
}

/// The relative residual ‖P A + Aᵀ P + Q‖_F / ‖Q‖_F a solved P may have (design/'s bound).
pub const LYAPUNOV_RTOL: f64 = 1e-10;
/// Seeded configurations over which a redesign's β* is estimated, before local refinement.
pub const BETA_SAMPLES: usize = 4096;
/// The best samples refined by coordinate search.
const BETA_REFINED: usize = 8;

/// What a redesign changes; `None` keeps the base design's value.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Overrides {
    /// K_p (n × n rows).
    pub kp: Option<Vec<Vec<f64>>>,
    /// K_v (n × n rows).
    pub kv: Option<Vec<Vec<f64>>>,
    /// Q (2n × 2n rows).
    pub q: Option<Vec<Vec<f64>>>,
    /// W (2n × 2n rows).
    pub w: Option<Vec<Vec<f64>>>,
    /// The designed r.
    pub r: Option<f64>,
}

impl Overrides {
    /// Whether anything but r changes (then P and β* are recomputed).
    #[must_use]
    pub fn redesigns(&self) -> bool {
        self.kp.is_some() || self.kv.is_some() || self.q.is_some() || self.w.is_some()
    }
}

fn dmatrix(rows: &[Vec<f64>]) -> DMatrix<f64> {
    DMatrix::from_fn(rows.len(), rows.len(), |i, j| rows[i][j])
}

fn rows_of(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows()).map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect()).collect()
}

/// `Err` naming `field` unless `m` is symmetric positive definite.
fn spd(field: &str, m: &DMatrix<f64>) -> Result<(), String> {
    let asym = (m - m.transpose()).amax();
    if asym > 1e-12 * m.amax().max(1.0) {
        return Err(format!("{field}: must be symmetric positive definite; it is not symmetric"));
    }
    let lam = SymmetricEigen::new(m.clone()).eigenvalues.min();
    if lam.partial_cmp(&0.0) != Some(core::cmp::Ordering::Greater) {
        return Err(format!("{field}: must be symmetric positive definite; smallest eigenvalue is {lam:.6e}"));
    }
    Ok(())
}

/// P with P A + Aᵀ P = −Q, A = [[0, I], [−K_p, −K_v]], by the Kronecker form of the equation
/// ((I ⊗ Aᵀ + Aᵀ ⊗ I) vec P = −vec Q, (2n)² unknowns), checked by its residual and P ≻ 0.
pub fn solve_lyapunov(kp: &DMatrix<f64>, kv: &DMatrix<f64>, q: &DMatrix<f64>) -> Result<DMatrix<f64>, String> {
    let n = kp.nrows();
    let m = 2 * n;
    let mut a = DMatrix::<f64>::zeros(m, m);
    for i in 0..n {
        a[(i, n + i)] = 1.0;
        for j in 0..n {
            a[(n + i, j)] = -kp[(i, j)];
            a[(n + i, n + j)] = -kv[(i, j)];
        }
    }
    let at = a.transpose();
    let eye = DMatrix::<f64>::identity(m, m);
    let big = eye.kronecker(&at) + at.kronecker(&eye);
    let rhs = DVector::from_iterator(m * m, q.iter().map(|x| -x));
    let vec_p = big.lu().solve(&rhs).ok_or("the Lyapunov equation is singular: K_p and K_v must make A stable")?;
    let p = DMatrix::from_column_slice(m, m, vec_p.as_slice());
    let p = (&p + p.transpose()) * 0.5;
    let residual = (&p * &a + &at * &p + q).norm() / q.norm();
    if residual.is_nan() || residual > LYAPUNOV_RTOL {
        return Err(format!("the Lyapunov solve is inaccurate: relative residual {residual:.3e} > {LYAPUNOV_RTOL:e}"));
    }
    spd("P", &p).map_err(|e| format!("{e} (K_p and K_v must make the error system stable)"))?;
    Ok(p)
}

impl<const N: usize> ControllerDesign<N> {
    /// This design with `o`'s changes. With new gains or weights, P is solved again and β*
    /// estimated as the largest ‖M(q)⁻¹ P₂ R‖₂² over [`BETA_SAMPLES`] seeded configurations in
    /// [−π, π]ⁿ and the base design's maximiser, the best refined by coordinate search. That is
    /// an estimate from below of design/'s supremum, and the source says so. Errors name the
    /// field (`kp`, `kv`, `q`, `w`, `r`).
    pub fn redesigned<A: Arm<N>>(&self, o: &Overrides) -> Result<Self, String> {
        let mut out = self.clone();
        if let Some(r) = o.r {
            if !(1e-12..=1e12).contains(&r) {
                return Err(format!("r: must be in [1e-12, 1e12], got {r:e}"));
            }
            out.gains.r = r;
        }
        if !o.redesigns() {
            return Ok(out);
        }
        let sized = |field: &str, v: &Option<Vec<Vec<f64>>>, base: Vec<Vec<f64>>, size: usize| {
            let m = v.clone().unwrap_or(base);
            if m.len() != size || m.iter().any(|r| r.len() != size) {
                return Err(format!("{field}: must be {size} x {size}"));
            }
            if m.iter().flatten().any(|x| !x.is_finite()) {
                return Err(format!("{field}: values must be finite"));
            }
            Ok(dmatrix(&m))
        };
        let square = |m: &[[f64; N]; N]| m.iter().map(|r| r.to_vec()).collect::<Vec<_>>();
        let kp = sized("kp", &o.kp, square(&self.gains.kp), N)?;
        let kv = sized("kv", &o.kv, square(&self.gains.kv), N)?;
        let base_q =
            self.q.clone().ok_or("q: the design this study runs records no Q (give q, or use the arm's IR)")?;
        let q = sized("q", &o.q, base_q, 2 * N)?;
        let w = sized("w", &o.w, self.w.clone(), 2 * N)?;
        spd("kp", &kp)?;
        spd("kv", &kv)?;
        spd("q", &q)?;
        let qw = &q - w.transpose() * &w;
        spd("q, w", &qw)
            .map_err(|_| "q, w: Q - W^T W must be positive definite for the H-infinity certificate".to_owned())?;
        let p = solve_lyapunov(&kp, &kv, &q)?;
        let best = estimate_beta::<N>(&p.rows(N, N).into_owned(), &qw, &self.maximiser, &|q| self.mass_matrix::<A>(q))
            .ok_or_else(|| "kp, kv, q, w: M(q)^-1 P2 R is not finite at a sampled configuration".to_owned())?;
        let block = |i0: usize, j0: usize| -> [[f64; N]; N] {
            core::array::from_fn(|i| core::array::from_fn(|j| p[(i0 + i, j0 + j)]))
        };
        out.gains = Design {
            kp: core::array::from_fn(|i| core::array::from_fn(|j| kp[(i, j)])),
            kv: core::array::from_fn(|i| core::array::from_fn(|j| kv[(i, j)])),
            p21: block(N, 0),
            p22: block(N, N),
            r: out.gains.r,
        };
        out.q = Some(rows_of(&q));
        out.w = rows_of(&w);
        out.p = Some(rows_of(&p));
        out.beta_star = best.1;
        out.maximiser = best.0.to_vec();
        // The sampled control-period limit is design/'s analysis; a redesign does not repeat it.
        out.max_control_period = f64::NAN;
        out.source = DesignSource::Redesigned { of: Box::new(self.source.clone()), beta_method: beta_method() };
        Ok(out)
    }

    /// This design with a known payload in the controller's model: the laws run on the model
    /// with `payload` attached to the last link, and β* = sup_q ‖M̂(q)⁻¹ P₂ R‖₂² is estimated
    /// again with that model's M̂, as [`ControllerDesign::redesigned`] estimates it (K_p, K_v,
    /// Q, W and P are unchanged; so is the sampled control-period limit, which is the nominal
    /// model's). Errors name the field relative to the payload (`payload.com`) or `q`.
    pub fn with_payload<A: Arm<N>>(&self, payload: Payload) -> Result<Self, String> {
        let mut out = self.clone();
        attach_to(&A::NOMINAL, N, &payload).map_err(|(field, m)| format!("{field}: {m}"))?;
        out.payload = Some(payload);
        let q = self.q.clone().ok_or("q: the design this study runs records no Q (use the arm's IR)")?;
        let (q, w) = (dmatrix(&q), dmatrix(&self.w));
        let qw = &q - w.transpose() * &w;
        let p2 = DMatrix::from_fn(N, 2 * N, |i, j| if j < N { self.gains.p21[i][j] } else { self.gains.p22[i][j - N] });
        let (at, beta) = estimate_beta::<N>(&p2, &qw, &self.maximiser, &|q| out.mass_matrix::<A>(q))
            .ok_or_else(|| "payload: M(q)^-1 P2 R is not finite at a sampled configuration".to_owned())?;
        out.beta_star = beta;
        out.maximiser = at.to_vec();
        out.source = DesignSource::Redesigned {
            of: Box::new(self.source.clone()),
            beta_method: format!("{} with the known payload in M", beta_method()),
        };
        Ok(out)
    }
}

fn beta_method() -> String {
    format!(
        "largest of {BETA_SAMPLES} seeded configurations and the base design's maximiser, the best {BETA_REFINED} \
         refined by coordinate search (an estimate from below of the supremum)"
    )
}

/// β* = sup_q ‖M(q)⁻¹ P₂ R‖₂², R = (Q − WᵀW)^(−1/2) (`qw` is Q − WᵀW, `p2` the lower block row of
/// P), estimated over [`BETA_SAMPLES`] seeded configurations in [−π, π]ⁿ and `maximiser`, the
/// best refined by coordinate search: where it is attained and the value, `None` if it is not
/// finite.
fn estimate_beta<const N: usize>(
    p2: &DMatrix<f64>,
    qw: &DMatrix<f64>,
    maximiser: &[f64],
    mass: &dyn Fn(&[f64; N]) -> [[f64; N]; N],
) -> Option<([f64; N], f64)> {
    let eig = SymmetricEigen::new(qw.clone());
    let r_half = &eig.eigenvectors
        * DMatrix::from_diagonal(&eig.eigenvalues.map(|l| 1.0 / l.sqrt()))
        * eig.eigenvectors.transpose();
    let p2r = p2 * r_half;
    let beta = |q: &[f64; N]| -> f64 {
        let m = mass(q);
        let m = DMatrix::from_fn(N, N, |i, j| m[i][j]);
        match m.lu().solve(&p2r) {
            Some(x) => x.singular_values().max().powi(2),
            None => f64::INFINITY,
        }
    };
    let mut rng = hinfgen_core::rng::Rng::new(0x5EED_BE7A);
    let mut points: Vec<([f64; N], f64)> = (0..BETA_SAMPLES)
        .map(|_| {
            let q: [f64; N] = rng.vector(-core::f64::consts::PI, core::f64::consts::PI);
            (q, beta(&q))
        })
        .collect();
    if maximiser.len() == N {
        let q: [f64; N] = core::array::from_fn(|i| maximiser[i]);
        points.push((q, beta(&q)));
    }
    points.sort_by(|a, b| b.1.total_cmp(&a.1));
    let mut best = points[0];
    for &(mut q, mut value) in points.iter().take(BETA_REFINED) {
        let mut step = 0.1;
        while step > 1e-7 {
            let mut moved = false;
            for i in 0..N {
                for sign in [1.0, -1.0] {
                    let mut t = q;
                    t[i] += sign * step;
                    let v = beta(&t);
                    if v > value {
                        (q, value, moved) = (t, v, true);
                    }
                }
            }
            if !moved {
                step *= 0.5;
            }
        }
        if value > best.1 {
            best = (q, value);
        }
    }
    best.1.is_finite().then_some(best)
}
