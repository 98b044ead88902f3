//! The report's sections, one file each, and the one list that orders them ([`list`]).
//!
//! A section is a function from the study's results ([`Input`]) to an optional [`Part`]: a
//! heading, blocks of markdown and tables, and the figures it draws. It also adds the values it
//! computed to the notes' placeholders ([`Values`]). Adding a section: write its file here, then
//! add its `mod` line and its entry in [`list`].

mod certificate;
pub mod extra;
mod friction;
mod notes;
mod paper;
mod results;
pub mod robustness;
mod saturation;
mod setup;
mod steady;

use hinfgen_sim::Arm;
use hinfgen_sim::friction::JointFriction;
use hinfgen_study::sweep::Sweep;
use hinfgen_study::{BatteryResult, RunResult, Study};

use crate::doc::{Figure, Section, Table};
pub use crate::notes::Values;

/// What every section reads: the study, its results and the simulated plant.
pub struct Input<'a, A: Arm<N>, const N: usize> {
    /// The validated study.
    pub study: &'a Study<N>,
    /// Every controller on every case.
    pub runs: &'a [RunResult<N>],
    /// The H∞ battery's results; empty when it did not run.
    pub battery: &'a [BatteryResult],
    /// The Monte Carlo sweep, when it ran.
    pub sweep: Option<&'a Sweep<N>>,
    /// Sections the caller adds after the built-in ones ([`crate::write_with`]).
    pub extra: &'a [Section],
    /// The simulated plant's parameters (payload attached), as the study's runs use them.
    pub plant: A::Params,
    /// The simulated plant's joint friction parameters.
    pub joints: [JointFriction; N],
}

/// One block of a part: a paragraph of markdown, or a table.
pub enum Block {
    /// Markdown.
    Text(String),
    /// A table, rendered by templates/table.md.
    Table(Table),
}

/// A section's part of the report.
pub struct Part {
    /// The `##` heading; `None` for the opening paragraph.
    pub title: Option<String>,
    /// The blocks under the heading, in order.
    pub blocks: Vec<Block>,
    /// The figures the section draws into figures/, listed at the end of the report.
    pub figures: Vec<Figure>,
}

/// A section: its parts of the report (none to leave it out), given the study's results.
pub type SectionFn<A, const N: usize> = fn(&Input<'_, A, N>, &mut Values) -> Result<Vec<Part>, String>;

/// The report's sections, in order. The notes come last: they may name any section's values.
#[must_use]
pub fn list<A: Arm<N>, const N: usize>() -> Vec<SectionFn<A, N>> {
    vec![
        setup::section::<A, N>,
        results::section::<A, N>,
        paper::section::<A, N>,
        steady::section::<A, N>,
        friction::section::<A, N>,
        saturation::section::<A, N>,
        certificate::section::<A, N>,
        robustness::section::<A, N>,
        extra::section::<A, N>,
        notes::section::<A, N>,
    ]
}
