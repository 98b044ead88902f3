//! The design IR (design/ir/*.json): serde structs for the raw JSON, and the validated, typed
//! form that the rest of codegen works on.
//!
//! Validation happens here, once, before anything is rendered: shapes, op names, temporaries
//! defined before use and defined once, every output element written exactly once, finite
//! constants. Every failure is an [`IrError`] that names the file, the function and the
//! instruction.
//!
//! The modules: [`document`] holds the typed sections of an IR file, [`ops`] the instruction set,
//! `raw` the serde form of what is validated further, and `validate` the [`Validator`-style
//! checks](parse) that turn the raw form into the typed one. The naming rules come from
//! [`crate::names`].

use std::path::Path;

mod document;
mod error;
mod ops;
mod raw;
mod validate;

pub use document::{
    Angles, ArmInfo, Certificate, Constants, Element, ElementType, Export, Function, Generator, GravityInfo, Ir,
    JointInfo, Model, Parameter, Port, Reference, Sampling,
};
pub use error::IrError;
pub use ops::{BinaryOp, Instr, UnaryOp};

/// The IR schema version this codegen reads (design/facts.toml, shared with design/).
pub fn schema_version() -> u32 {
    crate::names::facts().schema_version
}

/// Read and validate one IR file.
pub fn load(path: &Path) -> Result<Ir, IrError> {
    let text = std::fs::read_to_string(path).map_err(|source| IrError::Read { path: path.to_owned(), source })?;
    parse(&text, path)
}

/// Parse and validate IR text; `path` is used in messages only.
pub fn parse(text: &str, path: &Path) -> Result<Ir, IrError> {
    let raw: raw::RawIr =
        serde_json::from_str(text).map_err(|source| IrError::Parse { path: path.to_owned(), source })?;
    validate::Validator::new(path).ir(raw)
}
