//! The notes file of a study: its path, and its `{{key}}` and `{{a / b}}` placeholders resolved
//! against the values the sections computed (the keys are listed in the crate docs).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use hinfgen_study::Study;

use crate::doc::num;

/// Every value a notes file may name, by key; `None` for a value this run did not compute.
pub type Values = BTreeMap<String, Option<f64>>;

pub(crate) fn put(values: &mut Values, key: String, value: f64) {
    values.insert(key, Some(value));
}

/// The path of the study's notes file, relative to the study file.
#[must_use]
pub fn notes_path<const N: usize>(study: &Study<N>) -> Option<PathBuf> {
    let notes = study.file.notes.as_ref()?;
    Some(Path::new(&study.path).parent().unwrap_or(Path::new("")).join(notes))
}

/// Replace the `{{key}}` and `{{a / b}}` placeholders of a notes file (see the module docs).
///
/// `values` holds every key the study defines; `None` for a value this run did not compute (the
/// battery's under `--no-battery`, a steady state Newton's method did not find), which prints as
/// "–", so that the same notes serve every run of their study.
pub fn resolve_notes(text: &str, values: &Values, path: &str) -> Result<String, String> {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    let line_of = |rest: &str| text[..text.len() - rest.len()].matches('\n').count() + 1;
    while let Some(start) = rest.find("{{") {
        out.push_str(&rest[..start]);
        let after = &rest[start + 2..];
        let Some(end) = after.find("}}") else {
            return Err(format!("{path}: line {}: `{{{{` without a closing `}}}}`", line_of(&rest[start..])));
        };
        let inner = after[..end].trim();
        let lookup = |key: &str| {
            values.get(key.trim()).copied().ok_or_else(|| {
                format!(
                    "{path}: line {}: unknown placeholder `{}` in `{{{{{inner}}}}}` (keys are listed in the docs of runtime/report/src/lib.rs)",
                    line_of(&rest[start..]),
                    key.trim()
                )
            })
        };
        let value = match inner.split_once('/') {
            Some((a, b)) => {
                let (a, b) = (lookup(a)?, lookup(b)?);
                a.zip(b).map(|(a, b)| a / b)
            }
            None => lookup(inner)?,
        };
        out.push_str(&value.map_or("–".to_owned(), num));
        rest = &after[end + 2..];
    }
    out.push_str(rest);
    Ok(out)
}
