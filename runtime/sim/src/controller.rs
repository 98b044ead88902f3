//! The controller design the laws run with: the gains and weights the generated control laws
//! take at run time, with what the H∞ certificate of that design states. It is data, not code:
//! the study crate reads it from the arm's IR, so a change to an arm file's `[controller]` or
//! `[hinf]` needs a derivation and no compile; [`ControllerDesign::compiled`] gives the design
//! the generated crate was built with.

use crate::arm::{Arm, Design};

/// Where a design came from, for reports.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum DesignSource {
    /// The generated crate's `DESIGN` constants.
    Compiled,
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
    /// The longest stable zero-order-hold control period of the designed loop [s].
    pub max_control_period: f64,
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
            max_control_period: A::MAX_CONTROL_PERIOD,
            source: DesignSource::Compiled,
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
        let x: Vec<f64> = e.iter().chain(ed).copied().collect();
        self.w
            .iter()
            .map(|row| {
                let wx: f64 = row.iter().zip(&x).map(|(w, x)| w * x).sum();
                wx * wx
            })
            .sum()
    }
}
