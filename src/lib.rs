//! hinfgen: robust tracking controllers for robot arms.
//!
//! The runtime is four crates whose dependencies only go down:
//!
//! - `hinfgen-sim` (runtime/sim): the generated arms behind one trait, [`Arm`], the control laws,
//!   friction, disturbances, trajectories, integrators and the closed-loop analysis; no files;
//! - `hinfgen-study` (runtime/study): study files, their validation, the H∞ battery, the Monte
//!   Carlo sweep and `run_study`, a study end to end as a library call;
//! - `hinfgen-report` (runtime/report): report.md, its figures and CSV, one file per section;
//! - this package: the `hinfgen` CLI, the output folders it writes ([`output`]) and a study
//!   file into its report folder as one call ([`job`]), which the CLI and the Python binding share.
//!
//! This library re-exports the three under the module names the tests and benchmarks use.

pub mod job;
pub mod output;

pub use hinfgen_report as report;
pub use hinfgen_sim::{Arm, ControllerDesign, Design, ParamSet, PlanarParams, SpatialParams, rng};
pub use hinfgen_sim::{analysis, arm, controller, dispatch, disturbance, law, payload, trajectory};
pub use hinfgen_study as study;

/// The simulator: scenario, run, metrics, the control law ([`hinfgen_sim::simulate`]).
pub mod sim {
    pub use hinfgen_sim::controller::*;
    pub use hinfgen_sim::simulate::*;
}

/// Friction models: the simulator's per-joint friction and the study files' model names.
pub mod friction {
    pub use hinfgen_sim::friction::*;
    pub use hinfgen_study::FrictionModel;
}

/// The simulated plant: the study's `[plant]` table, the plant it builds, and the checks on its
/// values.
pub mod plant {
    pub use hinfgen_study::plant::*;
}

/// The Monte Carlo robustness sweep and its report section.
pub mod robustness {
    pub use hinfgen_report::sections::robustness::report_section;
    pub use hinfgen_study::sweep::*;
}
