//! Reading files: the study file and a disturbance time series. Everything below works on
//! parsed values.

use std::path::Path;

use hinfgen_sim::disturbance::{Series, SeriesError};

use crate::error::StudyError;
use crate::spec::StudyFile;

/// Read and validate a study file (shape only; arm-specific checks happen in [`crate::Study::new`]).
pub fn load(path: &Path) -> Result<StudyFile, StudyError> {
    let p = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| StudyError::Read { path: p.clone(), source })?;
    toml::from_str(&text).map_err(|e| StudyError::Parse { path: p, message: parse_message(&text, &e) })
}

/// One line for a TOML or schema error: `line L: <message> (in `<the line>`)`, so that a wrong
/// name shows its key and the names allowed.
fn parse_message(text: &str, e: &toml::de::Error) -> String {
    let message = e.message().trim_end().replace('\n', " ");
    match e.span() {
        Some(span) => {
            let line = text[..span.start.min(text.len())].matches('\n').count() + 1;
            let source = text.lines().nth(line - 1).unwrap_or_default().trim();
            format!("line {line}: {message} (in `{source}`)")
        }
        None => message,
    }
}

/// Read a disturbance time series: `t, w1, …, wN` rows (see [`Series::parse_csv`]).
pub fn read_series<const N: usize>(path: &str) -> Result<Series<N>, SeriesError> {
    let text = std::fs::read_to_string(path).map_err(|source| SeriesError::Read { path: path.to_owned(), source })?;
    Series::parse_csv(&text, path)
}
