//! Sections a caller adds ([`crate::write_with`]), after the built-in ones and before the notes.

use hinfgen_sim::Arm;

use super::{Block, Input, Part, Values};
use crate::doc::Section;
use crate::notes::put;

/// A [`Section`] as a part: its markdown, then its tables; its values join the notes' values.
#[must_use]
pub fn part(s: Section, values: &mut Values) -> Part {
    for (k, v) in s.values {
        put(values, k, v);
    }
    let mut blocks = vec![Block::Text(s.markdown)];
    blocks.extend(s.tables.into_iter().map(Block::Table));
    Part { title: Some(s.title), blocks, figures: s.figures }
}

/// The caller's sections, in order.
pub fn section<A: Arm<N>, const N: usize>(input: &Input<'_, A, N>, values: &mut Values) -> Result<Vec<Part>, String> {
    Ok(input.extra.iter().map(|s| part(s.clone(), values)).collect())
}
