//! The `Arm` trait: one interface over every generated arm, so the simulator and the tests are
//! generic over arms. It is hand-written; `hinfgen_generated::for_each_arm!` implements it for
//! every module that codegen wrote.

/// Physical parameters of a plant, per link. A simulated plant may differ from the
/// controller's nominal model (a payload, a mass error).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Params<const N: usize> {
    /// Link masses [kg].
    pub mass: [f64; N],
    /// Link lengths [m].
    pub length: [f64; N],
    /// Centre-of-mass distances from each link's joint, along the link [m].
    pub com: [f64; N],
    /// Link inertias about their centres of mass [kg m^2].
    pub inertia: [f64; N],
}

/// Vectors are `[f64; N]`, matrices row-major `[[f64; N]; N]`. Units: rad, rad/s, rad/s^2, N m.
pub trait Arm<const N: usize> {
    /// The arm's name (its arm file's stem).
    const NAME: &'static str;
    /// The nominal parameters the controllers were designed with.
    const NOMINAL: Params<N>;
    /// Whether q are relative joint angles (absolute link angles otherwise).
    const RELATIVE_ANGLES: bool;
    /// A point at distance d along a link at absolute angle θ sits at height d cos(θ + offset).
    const ANGLE_OFFSET: f64;
    /// Gravitational acceleration of the model [m/s²].
    const GRAVITY: f64;
    /// Control weight r of the H-infinity law the generated `hinf_*` functions use.
    const R: f64;
    /// β* of the certificate (see ../shared/design/hinf.md).
    const BETA_STAR: f64;
    /// Certified L2 gain of the H∞ law at r = `R`.
    const GAMMA_STAR: f64;
    /// Certified L2 gain of computed torque alone.
    const GAMMA_CTC_STAR: f64;

    /// |W x|² with x = [e; ė] and the arm's performance weight W.
    fn weighted_error_sq(e: &[f64; N], ed: &[f64; N]) -> f64;

    /// γ* of the H∞ law for another control weight `r` (the auxiliary input scaled by R / r).
    fn gamma_star_at(r: f64) -> f64 {
        (1.0 / r + 1.0 / Self::BETA_STAR).powf(-0.5)
    }

    /// M(q).
    fn mass_matrix(q: &[f64; N]) -> [[f64; N]; N];
    /// C(q, q̇).
    fn coriolis_matrix(q: &[f64; N], qd: &[f64; N]) -> [[f64; N]; N];
    /// C(q, q̇) q̇.
    fn coriolis_vector(q: &[f64; N], qd: &[f64; N]) -> [f64; N];
    /// G(q).
    fn gravity(q: &[f64; N]) -> [f64; N];
    /// τ = M q̈ + C q̇ + G.
    fn inverse_dynamics(q: &[f64; N], qd: &[f64; N], qdd: &[f64; N]) -> [f64; N];
    /// q̈ = M⁻¹ (τ − C q̇ − G).
    fn forward_dynamics(q: &[f64; N], qd: &[f64; N], tau: &[f64; N]) -> [f64; N];
    /// T(q, q̇) [J].
    fn kinetic_energy(q: &[f64; N], qd: &[f64; N]) -> f64;
    /// V(q) [J].
    fn potential_energy(q: &[f64; N]) -> f64;

    /// Eq. (7).
    fn computed_torque(q: &[f64; N], qd: &[f64; N], q_ref: &[f64; N], qd_ref: &[f64; N], qdd_ref: &[f64; N]) -> [f64; N];
    /// Eq. (8): u = (1/r) M⁻¹ (P₂₁ e + P₂₂ ė).
    fn hinf_auxiliary(q: &[f64; N], e: &[f64; N], ed: &[f64; N]) -> [f64; N];
    /// Eq. (9).
    fn hinf_torque(q: &[f64; N], qd: &[f64; N], q_ref: &[f64; N], qd_ref: &[f64; N], qdd_ref: &[f64; N]) -> [f64; N];

    /// M(q) of a plant with parameters `p`.
    fn mass_matrix_param(q: &[f64; N], p: &Params<N>) -> [[f64; N]; N];
    /// C(q, q̇) of a plant with parameters `p`.
    fn coriolis_matrix_param(q: &[f64; N], qd: &[f64; N], p: &Params<N>) -> [[f64; N]; N];
    /// C(q, q̇) q̇ of a plant with parameters `p`.
    fn coriolis_vector_param(q: &[f64; N], qd: &[f64; N], p: &Params<N>) -> [f64; N];
    /// G(q) of a plant with parameters `p`.
    fn gravity_param(q: &[f64; N], p: &Params<N>) -> [f64; N];
    /// Inverse dynamics of a plant with parameters `p`.
    fn inverse_dynamics_param(q: &[f64; N], qd: &[f64; N], qdd: &[f64; N], p: &Params<N>) -> [f64; N];
    /// Forward dynamics of a plant with parameters `p`.
    fn forward_dynamics_param(q: &[f64; N], qd: &[f64; N], tau: &[f64; N], p: &Params<N>) -> [f64; N];
    /// T(q, q̇) of a plant with parameters `p`.
    fn kinetic_energy_param(q: &[f64; N], qd: &[f64; N], p: &Params<N>) -> f64;
    /// V(q) of a plant with parameters `p`.
    fn potential_energy_param(q: &[f64; N], p: &Params<N>) -> f64;
}

/// Implements [`Arm`] for a generated module; called by `for_each_arm!`.
macro_rules! impl_arm {
    ($module:ident, $ty:ident, $n:literal) => {
        #[doc = concat!("The generated arm `", stringify!($module), "`.")]
        #[derive(Debug, Clone, Copy, Default)]
        pub struct $ty;

        impl Arm<$n> for $ty {
            const NAME: &'static str = stringify!($module);
            const NOMINAL: Params<$n> = Params {
                mass: g::$module::MASS,
                length: g::$module::LENGTH,
                com: g::$module::COM,
                inertia: g::$module::INERTIA,
            };
            const RELATIVE_ANGLES: bool = g::$module::RELATIVE_ANGLES;
            const ANGLE_OFFSET: f64 = g::$module::ANGLE_OFFSET;
            const GRAVITY: f64 = g::$module::GRAVITY;
            const R: f64 = g::$module::R;
            const BETA_STAR: f64 = g::$module::BETA_STAR;
            const GAMMA_STAR: f64 = g::$module::GAMMA_STAR;
            const GAMMA_CTC_STAR: f64 = g::$module::GAMMA_CTC_STAR;

            fn weighted_error_sq(e: &[f64; $n], ed: &[f64; $n]) -> f64 {
                g::$module::W
                    .iter()
                    .map(|row| {
                        let wx: f64 = row
                            .iter()
                            .enumerate()
                            .map(|(j, wij)| wij * if j < $n { e[j] } else { ed[j - $n] })
                            .sum();
                        wx * wx
                    })
                    .sum()
            }

            fn mass_matrix(q: &[f64; $n]) -> [[f64; $n]; $n] {
                g::$module::mass_matrix(q)
            }
            fn coriolis_matrix(q: &[f64; $n], qd: &[f64; $n]) -> [[f64; $n]; $n] {
                g::$module::coriolis_matrix(q, qd)
            }
            fn coriolis_vector(q: &[f64; $n], qd: &[f64; $n]) -> [f64; $n] {
                g::$module::coriolis_vector(q, qd)
            }
            fn gravity(q: &[f64; $n]) -> [f64; $n] {
                g::$module::gravity(q)
            }
            fn inverse_dynamics(q: &[f64; $n], qd: &[f64; $n], qdd: &[f64; $n]) -> [f64; $n] {
                g::$module::inverse_dynamics(q, qd, qdd)
            }
            fn forward_dynamics(q: &[f64; $n], qd: &[f64; $n], tau: &[f64; $n]) -> [f64; $n] {
                g::$module::forward_dynamics(q, qd, tau)
            }
            fn kinetic_energy(q: &[f64; $n], qd: &[f64; $n]) -> f64 {
                g::$module::kinetic_energy(q, qd)
            }
            fn potential_energy(q: &[f64; $n]) -> f64 {
                g::$module::potential_energy(q)
            }
            fn computed_torque(
                q: &[f64; $n], qd: &[f64; $n], q_ref: &[f64; $n], qd_ref: &[f64; $n], qdd_ref: &[f64; $n],
            ) -> [f64; $n] {
                g::$module::computed_torque(q, qd, q_ref, qd_ref, qdd_ref)
            }
            fn hinf_auxiliary(q: &[f64; $n], e: &[f64; $n], ed: &[f64; $n]) -> [f64; $n] {
                g::$module::hinf_auxiliary(q, e, ed)
            }
            fn hinf_torque(
                q: &[f64; $n], qd: &[f64; $n], q_ref: &[f64; $n], qd_ref: &[f64; $n], qdd_ref: &[f64; $n],
            ) -> [f64; $n] {
                g::$module::hinf_torque(q, qd, q_ref, qd_ref, qdd_ref)
            }
            fn mass_matrix_param(q: &[f64; $n], p: &Params<$n>) -> [[f64; $n]; $n] {
                g::$module::mass_matrix_param(q, &p.mass, &p.length, &p.com, &p.inertia)
            }
            fn coriolis_matrix_param(q: &[f64; $n], qd: &[f64; $n], p: &Params<$n>) -> [[f64; $n]; $n] {
                g::$module::coriolis_matrix_param(q, qd, &p.mass, &p.length, &p.com, &p.inertia)
            }
            fn coriolis_vector_param(q: &[f64; $n], qd: &[f64; $n], p: &Params<$n>) -> [f64; $n] {
                g::$module::coriolis_vector_param(q, qd, &p.mass, &p.length, &p.com, &p.inertia)
            }
            fn gravity_param(q: &[f64; $n], p: &Params<$n>) -> [f64; $n] {
                g::$module::gravity_param(q, &p.mass, &p.length, &p.com, &p.inertia)
            }
            fn inverse_dynamics_param(q: &[f64; $n], qd: &[f64; $n], qdd: &[f64; $n], p: &Params<$n>) -> [f64; $n] {
                g::$module::inverse_dynamics_param(q, qd, qdd, &p.mass, &p.length, &p.com, &p.inertia)
            }
            fn forward_dynamics_param(q: &[f64; $n], qd: &[f64; $n], tau: &[f64; $n], p: &Params<$n>) -> [f64; $n] {
                g::$module::forward_dynamics_param(q, qd, tau, &p.mass, &p.length, &p.com, &p.inertia)
            }
            fn kinetic_energy_param(q: &[f64; $n], qd: &[f64; $n], p: &Params<$n>) -> f64 {
                g::$module::kinetic_energy_param(q, qd, &p.mass, &p.length, &p.com, &p.inertia)
            }
            fn potential_energy_param(q: &[f64; $n], p: &Params<$n>) -> f64 {
                g::$module::potential_energy_param(q, &p.mass, &p.length, &p.com, &p.inertia)
            }
        }
    };
}

use hinfgen_generated as g;

hinfgen_generated::for_each_arm!(impl_arm);
