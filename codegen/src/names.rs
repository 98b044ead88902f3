//! Naming rules and facts shared with design/: the IR schema version, the identifier rule, Rust's
//! keywords, the generated crate's reserved module and type names, the parameter structs' names
//! and the CamelCase spelling of an arm's type.
//!
//! They are written once, in design/facts.toml, which design/facts.py loads in Python and this
//! module embeds and parses. The spelling rule is code on both sides (one line each); the file's
//! `type_name` cases are the contract both are tested against.
//!
//! This module imports nothing else of the crate, so every stage may ask it.

use std::collections::BTreeMap;
use std::sync::OnceLock;

use serde::Deserialize;

/// design/facts.toml as this build of codegen embeds it.
pub const FACTS_TOML: &str = include_str!("../../design/facts.toml");

/// The parsed facts file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Facts {
    /// The IR schema version design/ writes and codegen reads.
    pub schema_version: u32,
    /// The naming rules.
    pub names: NameRules,
    /// Model (the IR's `arm.model`) -> the generated crate's parameter struct.
    pub params_types: BTreeMap<String, ParamsType>,
    /// The controller design the laws take at run time.
    pub design: DesignType,
    /// Spelling cases: an arm name and its type name.
    pub type_name: Vec<TypeNameCase>,
    /// Names and whether they match the identifier rule.
    pub identifier_case: Vec<IdentifierCase>,
}

/// What a name in the IR may be.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NameRules {
    /// The identifier pattern, as a regular expression (quoted in messages; [`is_identifier`]
    /// implements it).
    pub identifier: String,
    /// Rust's strict and reserved keywords.
    pub rust_keywords: Vec<String>,
    /// Module names an arm may not take.
    pub reserved_modules: Vec<String>,
    /// Type names an arm's type may not take, besides the parameter structs.
    pub reserved_types: Vec<String>,
}

/// The parameter struct of one model.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParamsType {
    pub name: String,
    /// Its doc comment.
    pub doc: String,
}

/// The controller design struct: its name, its doc and the law ports that are its fields.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DesignType {
    pub name: String,
    /// Its doc comment.
    pub doc: String,
    /// The ports, in the order every law lists them after its signals.
    pub ports: Vec<String>,
}

/// One spelling case: `name` becomes the type `type`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TypeNameCase {
    pub name: String,
    #[serde(rename = "type")]
    pub type_name: String,
}

/// One identifier case.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IdentifierCase {
    pub name: String,
    pub valid: bool,
}

/// The facts, parsed once. The file is part of the build, and the tests below parse it, so a
/// malformed file fails the build's tests rather than a user's run.
pub fn facts() -> &'static Facts {
    static FACTS: OnceLock<Facts> = OnceLock::new();
    FACTS.get_or_init(|| toml::from_str(FACTS_TOML).expect("design/facts.toml is valid (see names.rs's tests)"))
}

/// Whether `name` matches the identifier rule `[a-z][a-z0-9_]*`.
pub fn is_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    chars.next().is_some_and(|c| c.is_ascii_lowercase())
        && chars.all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
}

/// Whether `name` is a Rust keyword.
pub fn is_rust_keyword(name: &str) -> bool {
    facts().names.rust_keywords.iter().any(|k| k == name)
}

/// Whether an arm may not be called `name` (a module of the generated crate or a crate it names).
pub fn is_reserved_module(name: &str) -> bool {
    facts().names.reserved_modules.iter().any(|k| k == name)
}

/// Whether an arm's type may not be called `type_name` (a type of the generated crate).
pub fn is_reserved_type(type_name: &str) -> bool {
    let f = facts();
    f.names
        .reserved_types
        .iter()
        .chain(f.params_types.values().map(|t| &t.name))
        .chain(core::iter::once(&f.design.name))
        .any(|k| k == type_name)
}

/// The parameter struct of the arms of `model` (the IR spelling, e.g. `planar`). Panics for a
/// model facts.toml does not name: the IR's model enum and the file are tested to agree.
pub fn params_type(model: &str) -> &'static ParamsType {
    facts().params_types.get(model).unwrap_or_else(|| panic!("design/facts.toml names no params type for {model}"))
}

/// An arm's type name: `paper_2link` -> `Paper2link` (the `type_name` cases of facts.toml).
pub fn camel_case(snake: &str) -> String {
    snake
        .split('_')
        .filter(|s| !s.is_empty())
        .map(|s| {
            let mut c = s.chars();
            c.next().map(|first| first.to_ascii_uppercase().to_string() + c.as_str()).unwrap_or_default()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_spelling_follows_the_shared_cases() {
        assert!(!facts().type_name.is_empty());
        for case in &facts().type_name {
            assert_eq!(camel_case(&case.name), case.type_name, "{}", case.name);
        }
    }

    #[test]
    fn the_identifier_rule_follows_the_shared_cases() {
        assert!(!facts().identifier_case.is_empty());
        for case in &facts().identifier_case {
            assert_eq!(is_identifier(&case.name), case.valid, "{:?}", case.name);
        }
        assert_eq!(facts().names.identifier, "[a-z][a-z0-9_]*", "is_identifier implements this pattern");
    }

    #[test]
    fn the_reserved_names_are_read() {
        assert!(is_reserved_type("Arm") && is_reserved_module("lib") && is_rust_keyword("fn"));
        assert!(!is_reserved_type("Paper2link") && !is_reserved_module("paper_2link") && !is_rust_keyword("q"));
    }
}
