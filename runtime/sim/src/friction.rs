//! Joint friction models of "Tracking control of robots using Global H∞ robust control"
//! (section 2.2), with the corrections of docs/paper-notes.md.
//!
//! Each joint's friction torque adds to the disturbance w of the plant
//! `M q̈ + C q̇ + G + w = τ`. Dahl and LuGre carry one internal state per joint.

/// The friction of one joint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Friction {
    /// No friction.
    None,
    /// Eq. (2): F = F_v q̇ + F_c sgn(q̇), with sgn(0) = 0. F_v [N m s/rad] is viscous, F_c [N m].
    CoulombViscous {
        /// Coulomb level F_c [N m].
        fc: f64,
        /// Viscous coefficient F_v [N m s/rad].
        fv: f64,
    },
    /// Eqs. (3)–(4): Ḟ_d = σ₀ q̇ − σ₀ |q̇| F_d / F_c, F = σ₁ q̇ + F_d. State: F_d [N m].
    Dahl {
        /// Stiffness σ₀ [N m/rad].
        sigma0: f64,
        /// Coulomb level F_c, the bound of F_d [N m].
        fc: f64,
        /// Viscous coefficient σ₁ [N m s/rad].
        sigma1: f64,
    },
    /// Eq. (5), the standard LuGre model: ż = v − |v| z / g(v), σ₀ g(v) = F_c + (F_s − F_c) e^{−(v/v_s)²},
    /// F = σ₀ z + σ₂ ż + σ₁ v (σ₁ viscous, σ₂ damping, in the paper's naming). State: z [rad].
    LuGre {
        /// Bristle stiffness σ₀ [N m/rad].
        sigma0: f64,
        /// Viscous coefficient σ₁ [N m s/rad].
        sigma1: f64,
        /// Bristle damping σ₂ [N m s/rad].
        sigma2: f64,
        /// Coulomb level F_c [N m].
        fc: f64,
        /// Stiction level F_s [N m].
        fs: f64,
        /// Stribeck velocity v_s [rad/s].
        vs: f64,
    },
}

/// The signum with sgn(0) = 0: at exact rest Coulomb friction transmits no torque. With a
/// fixed-step integrator the velocity is almost never exactly 0, so this choice only matters
/// at the initial rest state; it keeps the model deterministic there.
pub fn sgn(v: f64) -> f64 {
    if v > 0.0 {
        1.0
    } else if v < 0.0 {
        -1.0
    } else {
        0.0
    }
}

impl Friction {
    /// Whether the model has an internal state.
    pub fn has_state(&self) -> bool {
        matches!(self, Friction::Dahl { .. } | Friction::LuGre { .. })
    }

    /// The time derivative of the internal state at joint velocity `v` [rad/s] and state `z`.
    pub fn state_rate(&self, v: f64, z: f64) -> f64 {
        match *self {
            Friction::None | Friction::CoulombViscous { .. } => 0.0,
            Friction::Dahl { sigma0, fc, .. } => sigma0 * v - sigma0 * v.abs() * z / fc,
            Friction::LuGre { sigma0, fc, fs, vs, .. } => {
                let g = (fc + (fs - fc) * (-(v / vs) * (v / vs)).exp()) / sigma0;
                v - v.abs() * z / g
            }
        }
    }

    /// The friction torque [N m] at joint velocity `v` and state `z`.
    pub fn torque(&self, v: f64, z: f64) -> f64 {
        match *self {
            Friction::None => 0.0,
            Friction::CoulombViscous { fc, fv } => fv * v + fc * sgn(v),
            Friction::Dahl { sigma1, .. } => sigma1 * v + z,
            Friction::LuGre { sigma0, sigma1, sigma2, .. } => sigma0 * z + sigma2 * self.state_rate(v, z) + sigma1 * v,
        }
    }
}

/// One joint's friction parameters (paper section 4), from which each model takes its own
/// (the study's `FrictionModel` picks the model).
#[derive(Debug, Clone, Copy)]
pub struct JointFriction {
    /// Dahl/LuGre bristle stiffness.
    pub sigma0: f64,
    /// Viscous coefficient [N m s/rad].
    pub sigma1: f64,
    /// LuGre bristle damping.
    pub sigma2: f64,
    /// Coulomb level [N m].
    pub fc: f64,
    /// Stiction level [N m].
    pub fs: f64,
    /// Stribeck velocity [rad/s].
    pub vs: f64,
}

/// The friction of runs without a study file on an arm without URDF friction: the values of the
/// paper's joint 1 (section 4) on every joint.
pub const GENERIC_FRICTION: JointFriction =
    JointFriction { sigma0: 1.0, sigma1: 1.0, sigma2: 1.0, fc: 5.0, fs: 1.0, vs: 0.01 };
