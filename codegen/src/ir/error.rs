//! The one error type of reading an IR file.

use std::path::PathBuf;

/// Everything that can be wrong with an IR file.
#[derive(Debug, thiserror::Error)]
pub enum IrError {
    #[error("{path}: cannot read: {source}")]
    Read { path: PathBuf, source: std::io::Error },
    #[error("{path}: not a valid IR document: {source}")]
    Parse { path: PathBuf, source: serde_json::Error },
    #[error("{path}: {context}: {message}")]
    Invalid { path: PathBuf, context: String, message: String },
}
