//! Sections a caller adds ([`crate::write_with`]), after the built-in ones and before the notes.

use hinfgen_sim::Arm;

use crate::notes::Values;
use crate::part::{Input, Part};

/// The caller's sections, in order.
pub fn section<A: Arm<N>, const N: usize>(input: &Input<'_, A, N>, values: &mut Values) -> Result<Vec<Part>, String> {
    Ok(input.extra.iter().map(|s| Part::of_section(s.clone(), values)).collect())
}
