//! hinfgen: robust tracking controllers for robot arms.
//!
//! The runtime is four crates whose dependencies only go down:
//!
//! - `hinfgen-sim` (runtime/sim): the generated arms behind one trait, [`Arm`], the control laws,
//!   friction, disturbances, trajectories, integrators and the closed-loop analysis; no files;
//! - `hinfgen-study` (runtime/study): study files, their validation, the H∞ battery, the Monte
//!   Carlo sweep and `run_study`, a study end to end as a library call;
//! - `hinfgen-report` (runtime/report): report.md, its figures and CSV, one file per section;
//! - `hinfgen-cli` (runtime/cli): the command line, generic over the arm, and the output
//!   folders it writes ([`output`]);
//! - `hinfgen-entries` (runtime/entries, generated): the commands compiled for each arm, one
//!   crate per arm;
//! - this package: the `hinfgen` binary over every arm, and a study file into its report folder
//!   as one call over every arm ([`job`]), which the CLI and the Python binding share.
//!
//! This library re-exports them under the module names the tests and benchmarks use, with the
//! arms by name ([`arm`], [`dispatch`]).

pub use hinfgen_cli::output;
pub use hinfgen_report as report;
pub use hinfgen_sim::{Arm, ControllerDesign, Design, ParamSet, PlanarParams, SpatialParams, rng};
pub use hinfgen_sim::{analysis, controller, disturbance, law, linear, payload, trajectory};
pub use hinfgen_study as study;

/// The generated arms behind one trait, and each arm's type by name (`hinfgen::arm::Ur5`).
pub mod arm {
    pub use hinfgen_sim::arm::*;

    macro_rules! reexport {
        ($module:ident, $ty:ident, $n:literal) => {
            pub use hinfgen_generated::$module::$ty;
        };
    }

    hinfgen_generated::for_each_arm!(reexport);
}

/// Work for an arm chosen by name at run time.
pub mod dispatch {
    pub use hinfgen_sim::dispatch::ArmVisitor;

    /// Call `v.visit::<A, N>()` for the arm called `name`; `None` if there is no such arm.
    pub fn with_arm<V: ArmVisitor>(name: &str, v: V) -> Option<V::Output> {
        macro_rules! try_arm {
            ($module:ident, $ty:ident, $n:literal) => {
                if name == stringify!($module) {
                    return Some(v.visit::<crate::arm::$ty, $n>());
                }
            };
        }
        hinfgen_generated::for_each_arm!(try_arm);
        None
    }

    /// Names of all generated arms.
    #[must_use]
    pub fn arm_names() -> &'static [&'static str] {
        hinfgen_generated::ARMS
    }
}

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

/// A study file into its report folder over every compiled arm: the whole of `hinfgen study` as
/// one call, for the Python binding; and a study's sweep in shards, for a cluster's workers.
pub mod job {
    use std::path::Path;

    use hinfgen_study::{Progress, RunOptions};

    /// [`hinfgen_cli::job::run_study_to_folder`] over every arm's entry.
    pub fn run_study_to_folder(
        file: &Path,
        ir: &Path,
        out: &Path,
        options: &RunOptions,
        progress: &dyn Progress,
    ) -> Result<Vec<String>, String> {
        hinfgen_cli::job::run_study_to_folder(hinfgen_entries::ARMS, file, ir, out, options, progress)
    }

    pub use hinfgen_cli::job::SweepPlan;
    pub use hinfgen_study::sweep::FlatOutcomes;

    /// [`hinfgen_cli::job::run_study_with_outcomes_to_folder`] over every arm's entry.
    pub fn run_study_with_outcomes_to_folder(
        file: &Path,
        ir: &Path,
        out: &Path,
        options: &RunOptions,
        progress: &dyn Progress,
        given: &FlatOutcomes,
    ) -> Result<Vec<String>, String> {
        hinfgen_cli::job::run_study_with_outcomes_to_folder(
            hinfgen_entries::ARMS,
            file,
            ir,
            out,
            options,
            progress,
            given,
        )
    }

    pub use hinfgen_cli::job::{FrozenFlat, FrozenPointFlat, MarginsFlat, SampledFlat};

    /// [`hinfgen_cli::job::frozen_analysis`] over every arm's entry.
    pub fn frozen_analysis(file: &Path, ir: &Path) -> Result<Vec<FrozenFlat>, String> {
        hinfgen_cli::job::frozen_analysis(hinfgen_entries::ARMS, file, ir)
    }

    /// [`hinfgen_cli::job::sweep_plan`] over every arm's entry.
    pub fn sweep_plan(file: &Path, ir: &Path, options: &RunOptions) -> Result<SweepPlan, String> {
        hinfgen_cli::job::sweep_plan(hinfgen_entries::ARMS, file, ir, options)
    }

    /// [`hinfgen_cli::job::sweep_shard`] over every arm's entry.
    pub fn sweep_shard(
        file: &Path,
        ir: &Path,
        options: &RunOptions,
        start: usize,
        stop: usize,
        threads: usize,
    ) -> Result<FlatOutcomes, String> {
        hinfgen_cli::job::sweep_shard(hinfgen_entries::ARMS, file, ir, options, start, stop, threads)
    }
}
