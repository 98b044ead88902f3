//! An arm's module constants, printed as design/ lists them in the IR's `exports`: each one's
//! Rust type (in the module, in the `Arm` trait and in its impl), its literal and its doc.

use super::structs::ConstView;
use super::types::{self, array_type, f64_literal};
use crate::interface::TraitConst;
use crate::ir::{Element, ElementType, Export};

/// The element type; a string constant is `&'static str` in the trait and its impl, where the
/// lifetime cannot be elided.
fn element_type(ty: ElementType, in_trait: bool) -> &'static str {
    match ty {
        ElementType::F64 => "f64",
        ElementType::Bool => "bool",
        ElementType::Usize => "usize",
        ElementType::Str if in_trait => "&'static str",
        ElementType::Str => "&str",
    }
}

fn literal(e: &Element) -> String {
    match e {
        Element::F64(x) if *x == f64::INFINITY => "f64::INFINITY".to_owned(),
        Element::F64(x) if *x == f64::NEG_INFINITY => "f64::NEG_INFINITY".to_owned(),
        Element::F64(x) => f64_literal(*x),
        Element::Bool(b) => b.to_string(),
        Element::Usize(k) => k.to_string(),
        Element::Str(s) => format!("{s:?}"),
    }
}

/// One module constant.
pub(super) fn const_view(e: &Export) -> ConstView {
    let items: Vec<String> = e.elements.iter().map(literal).collect();
    let value = match e.shape[..] {
        [] => items[0].clone(),
        [_] => format!("[{}]", items.join(", ")),
        [_, cols, ..] => {
            let rows: Vec<String> = items.chunks(cols).map(|row| format!("[{}]", row.join(", "))).collect();
            format!("[{}]", rows.join(", "))
        }
    };
    let dims: Vec<String> = e.shape.iter().map(usize::to_string).collect();
    ConstView { doc: e.doc.clone(), name: e.name.clone(), ty: array_type(element_type(e.ty, false), &dims), value }
}

/// A trait constant's type, with the joint count spelled `n` (`N` in the trait, a number in an
/// impl).
pub(super) fn trait_const_type(c: &TraitConst, n: &str) -> String {
    types::kind_of(element_type(c.ty, true), c.kind, n)
}
