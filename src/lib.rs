//! hinfgen: robust tracking controllers for robot arms.
//!
//! The dynamics and controllers of every arm are generated into `hinfgen-generated` from the
//! arm files in design/arms; this crate puts them behind one trait, [`Arm`], and simulates them.

pub mod arm;
pub mod integrate;

pub use arm::{Arm, Params};
