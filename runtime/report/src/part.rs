//! What a report section reads ([`Input`]) and gives ([`Part`]); the sections themselves are
//! the files of [`crate::sections`].

use hinfgen_sim::Arm;
use hinfgen_sim::friction::JointFriction;
use hinfgen_study::sweep::Sweep;
use hinfgen_study::worst::WorstCase;
use hinfgen_study::{BatteryResult, RunResult, Study};

use crate::doc::{Figure, Section, Table};
use crate::notes::{Values, put};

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
    /// The worst plant per swept controller and case, when the search ran (else empty).
    pub worst: &'a [WorstCase<N>],
    /// Sections the caller adds after the built-in ones ([`crate::write_with`]).
    pub extra: Vec<Section>,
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

impl Part {
    /// A [`Section`] as a part: its markdown, then its tables; its values join the notes' values.
    #[must_use]
    pub fn of_section(s: Section, values: &mut Values) -> Part {
        for (k, v) in s.values {
            put(values, k, v);
        }
        let mut blocks = vec![Block::Text(s.markdown)];
        blocks.extend(s.tables.into_iter().map(Block::Table));
        Part { title: Some(s.title), blocks, figures: s.figures }
    }
}
