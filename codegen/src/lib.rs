//! hinfgen-codegen: renders the design IR (design/ir/*.json) into the `hinfgen-generated` crate.
//!
//! Stages, each with one artefact: [`ir`] parses and validates the JSON into typed structs,
//! [`view`] decides everything that gets printed, and [`render`] runs the askama templates and
//! formats the result with prettyplease.

pub mod interface;
pub mod ir;
pub mod render;
pub mod view;
