//! hinfgen-codegen: renders the design IR (design/ir/*.json) into the `hinfgen-generated` crate.
//!
//! Stages, each with one artefact: [`ir`] parses and validates the JSON into typed structs,
//! [`interface`] reads the `Arm` trait off it, [`lower`] runs the passes over each function
//! (sine–cosine pairing, multiply–add fusion, slot allocation), [`view`] decides everything that
//! gets printed, and [`render`] runs the askama templates and formats the result with
//! prettyplease. [`commit`] writes a set of files so that a kill or a failure leaves the old set
//! or the new one (docs/commit-protocol.md).
//!
//! Imports go one way, down this list: `main` → `render` → `view` → `interface` and `lower` →
//! `ir` → `names`; `render` also uses `commit`, and `names` and `commit` import nothing of the
//! crate. [`ffi`] renders the C ABI crate and its C and C++ headers beside the generated crate:
//! `main` → `ffi` → `render`, `interface`. Inside `ir`, `lower` and `view`, `mod.rs` only declares and re-exports. [`names`]
//! holds the facts shared with design/ (design/facts.toml).

// A build tool that nothing links against: `missing_docs`, from the workspace lints, is for the
// runtime crates. The items here carry docs where a reader of the generator needs them.
#![allow(missing_docs)]

pub mod commit;
pub mod ffi;
pub mod interface;
pub mod ir;
pub mod lower;
pub mod names;
pub mod render;
pub mod view;
