//! hinfgen-study: study files and what they run.
//!
//! A study file (design/studies/*.toml) names an arm, a trajectory, controllers and cases, and
//! optionally a simulated plant, the empirical H∞ battery and a Monte Carlo sweep. This crate
//! parses it ([`spec`], [`load`]), validates it against the arm ([`Study::new`]), and runs it
//! ([`run_study`]), returning the results as data; it draws nothing (the report crate does).
//!
//! Modules, each importing only those listed before it and `hinfgen-sim`: [`design`] (the arm's
//! controller design, from its IR), [`error`], [`plant`]
//! (the `[plant]` table and the plant it builds), [`spec`] (the file's serde types), [`load`]
//! (reading files), [`study`] (validation and the runs), [`battery`], [`sweep`] (Monte Carlo),
//! [`worst`] (the worst plant in the sweep's box), [`frozen`] (the frozen-configuration linear
//! analysis) and [`run`] ([`run_study`]).

pub mod battery;
pub mod design;
pub mod error;
pub mod frozen;
pub mod load;
pub mod plant;
pub mod run;
pub mod spec;
pub mod study;
pub mod sweep;
pub mod worst;

pub use battery::*;
pub use design::{DesignError, read_design};
pub use error::*;
pub use load::*;
pub use plant::PlantFile;
pub use run::*;
pub use spec::*;
pub use study::*;
