//! hinfgen: robust tracking controllers for robot arms.
//!
//! The dynamics and controllers of every arm are generated into `hinfgen-generated` from the
//! arm files in design/arms; this crate puts them behind one trait, [`Arm`], and simulates them
//! in closed loop with friction and disturbances ([`sim`]).

pub mod analysis;
pub mod arm;
pub mod dispatch;
pub mod disturbance;
pub mod friction;
pub mod output;
pub mod payload;
pub mod plant;
pub mod report;
pub mod rnea;
pub mod robustness;
pub mod sim;
pub mod study;
pub mod trajectory;

pub use arm::{Arm, ParamSet, PlanarParams, SpatialParams};
pub use hinfgen_core::rng;
