//! hinfgen-sim: the closed-loop simulator of the generated arms.
//!
//! The dynamics and controllers of every arm are generated from the arm files in design/arms,
//! one crate per arm, behind one trait, [`Arm`] (the crate `hinfgen-generated-base`, the only
//! generated crate this one depends on). This crate simulates any arm generically, in closed loop with friction and disturbances ([`simulate`]). It reads no files and knows no
//! file format, CLI or report: the study crate (`hinfgen-study`) builds its scenarios from
//! study files, and the report crate (`hinfgen-report`) draws the results.
//!
//! Modules, each importing only those listed before it: [`arm`] and [`dispatch`] (the arms' trait,
//! and work for an arm chosen at run time), [`controller`] (the design the laws run with), [`trajectory`], [`friction`],
//! [`disturbance`], [`payload`], [`plant`], [`law`] (the control laws), [`limits`] (joint limits
//! and hard stops), `integrate` (RK4, Dormand–Prince), [`simulate`] (scenario, run, metrics), [`linear`] (frequency responses,
//! H∞ norms, poles, disk margins and the zero-order hold of a linear loop) and [`analysis`] (the
//! closed loop's steady state, poles, frozen-configuration gain and linearisation).

pub mod analysis;
pub mod arm;
pub mod controller;
pub mod dispatch;
pub mod disturbance;
pub mod friction;
mod integrate;
pub mod law;
pub mod limits;
pub mod linear;
pub mod payload;
pub mod plant;
pub mod simulate;
pub mod trajectory;

pub use arm::{Arm, Design, ParamSet, PlanarParams, SpatialParams};
pub use controller::{ControllerDesign, DesignSource};
pub use hinfgen_core::rng;
pub use law::{Law, Precision};
pub use limits::{HardStops, Limits};
pub use nalgebra::{Complex, DMatrix};
pub use simulate::{Integrator, Metrics, Run, Sample, Scenario, SimError, simulate, simulate_metrics};
