//! hinfgen's checks of generated arms, generic over [`hinfgen_generated::Arm`]:
//!
//! - [`cross_check`]: every generated function against the values CasADi computed for it
//!   (design/ir/<arm>.reference.json), through the arm's table of functions by name;
//! - [`physics`]: properties that hold for any rigid-body arm (M = Mᵀ ≻ 0, Ṁ − 2C skew,
//!   FD ∘ ID = id, G = ∂V/∂q, T = ½ q̇ᵀ M q̇, energy conservation), with tolerances derived from
//!   the arm's own scales, so that an arm added by a user passes without editing one.
//!
//! - [`single`]: the f32 functions (each arm crate's feature `f32`) against the f64 ones, with
//!   an error bound derived from the IR state by state (running error analysis);
//! - [`rnea`]: a recursive Newton–Euler inverse dynamics of planar chains, derived by hand,
//!   against which the root's tests/rnea.rs checks the generated one and bench/ measures it.
//!
//! `tests/arms.rs` runs both for every arm compiled into `hinfgen-generated`; the random-arm
//! sweep (`make test-sweep`) runs them for arms it derives in a scratch crate.

// Matrix identities read m[i][j] beside m[j][i]: index loops say that more plainly than iterators.
#![allow(clippy::needless_range_loop)]

pub mod cross_check;
pub mod integrate;
pub mod physics;
pub mod rnea;
pub mod single;

/// Implements a test module per arm: `$m!(module, TypeName, N)` from `for_each_arm!` becomes
/// `mod module { cross_check; physics }`, reading the reference from `$reference_dir`.
#[macro_export]
macro_rules! arm_tests {
    ($reference_dir:expr, $module:ident, $ty:ident, $n:literal) => {
        mod $module {
            type A = $crate::__generated::$module::$ty;
            #[test]
            fn cross_check() {
                let path = std::path::Path::new($reference_dir).join(concat!(stringify!($module), ".reference.json"));
                $crate::cross_check::check::<A, $n>(&path);
            }
            #[test]
            fn mass_matrix_is_spd() {
                $crate::physics::mass_matrix_spd::<A, $n>(1);
            }
            #[test]
            fn mdot_minus_2c_is_skew() {
                $crate::physics::mdot_minus_2c_skew::<A, $n>(2);
            }
            #[test]
            fn coriolis_vector_is_id_minus_gravity() {
                $crate::physics::coriolis_consistency::<A, $n>(3);
            }
            #[test]
            fn forward_inverts_inverse_dynamics() {
                $crate::physics::forward_inverse_identity::<A, $n>(4);
            }
            #[test]
            fn gravity_is_gradient_of_potential() {
                $crate::physics::gravity_is_potential_gradient::<A, $n>(5);
            }
            #[test]
            fn kinetic_energy_matches_mass_matrix() {
                $crate::physics::kinetic_energy_is_quadratic_form::<A, $n>(6);
            }
            #[test]
            fn energy_is_conserved() {
                $crate::physics::energy_conserved::<A, $n>(7);
            }
        }
    };
}

#[doc(hidden)]
pub use hinfgen_generated as __generated;
