//! The report's sections, one file each, and the one list that orders them ([`list`]).
//!
//! A section is a function from the study's results ([`crate::part::Input`]) to its parts
//! ([`crate::part::Part`]: a heading, blocks of markdown and tables, and the figures it draws).
//! It also adds the values it computed to the notes' placeholders ([`crate::notes::Values`]). Adding a section: write its file here, then
//! add its `mod` line and its entry in [`list`].

mod certificate;
mod design;
pub mod extra;
mod friction;
mod limits;
mod linear;
mod notes;
mod paper;
mod precision;
mod results;
pub mod robustness;
mod saturation;
mod setup;
mod steady;
mod worst;

use hinfgen_sim::Arm;

use crate::part::SectionFn;

/// The report's sections, in order. The notes come last: they may name any section's values.
#[must_use]
pub fn list<A: Arm<N>, const N: usize>() -> Vec<SectionFn<A, N>> {
    vec![
        setup::section::<A, N>,
        design::section::<A, N>,
        results::section::<A, N>,
        paper::section::<A, N>,
        precision::section::<A, N>,
        steady::section::<A, N>,
        friction::section::<A, N>,
        saturation::section::<A, N>,
        limits::section::<A, N>,
        certificate::section::<A, N>,
        linear::section::<A, N>,
        robustness::section::<A, N>,
        worst::section::<A, N>,
        extra::section::<A, N>,
        notes::section::<A, N>,
    ]
}
