//! View structs: everything the templates print, already decided and formatted.
//!
//! Templates only loop and insert. Every choice (types, access paths, literal formatting,
//! which inputs are unused, doc text) is made here, once, or in design/ where the IR records it
//! (the module constants' names, values and docs: the IR's `exports`).
//!
//! [`structs`] holds the view structs the templates read; [`module`] builds a module's view and
//! the crate's `Arm` trait, [`function`] prints the functions the [`crate::lower`] passes produce,
//! [`constants`] the exports, and [`types`] spells every type and number.

pub mod constants;
pub mod function;
pub mod module;
pub mod structs;
pub mod types;

pub use function::{binary_expr, function_view, unary_expr};
pub use module::{lanes_view, module_view, single_view, trait_view};
pub use structs::*;
pub use types::f64_literal;
