//! The study's notes file, its placeholders resolved; last, so that every value is known.

use crate::notes::{notes_path, resolve_notes};
use hinfgen_sim::Arm;

use crate::notes::Values;
use crate::part::{Block, Input, Part};

/// The notes section, for a study that names a notes file.
pub fn section<A: Arm<N>, const N: usize>(input: &Input<'_, A, N>, values: &mut Values) -> Result<Vec<Part>, String> {
    let study = input.study;
    let notes = match notes_path(study) {
        None => None,
        Some(p) => {
            let shown = p.display().to_string();
            let text = std::fs::read_to_string(&p).map_err(|e| format!("{}: notes: {shown}: {e}", study.path))?;
            let text = resolve_notes(text.trim_end(), values, &shown)?;
            Some((shown, text))
        }
    };
    Ok(notes
        .map(|(path, text)| Part {
            title: Some(format!("Notes on this study (`{path}`)")),
            blocks: vec![Block::Text(text)],
            figures: Vec::new(),
        })
        .into_iter()
        .collect())
}
