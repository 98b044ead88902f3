//! How a value's Rust type and an `f64` literal are spelled: one rule for the functions' ports,
//! the trait's methods and the module constants. A value is a scalar, a vector or a row-major matrix of one element type;
//! arguments take arrays by reference and scalars by value.

use crate::interface::Kind;
use crate::ir::Port;

/// A scalar (`dims` empty), a vector (`[k]`) or a row-major matrix (`[rows, cols]`) of `element`.
pub fn array_type(element: &str, dims: &[String]) -> String {
    match dims {
        [] => element.to_owned(),
        [k] => format!("[{element}; {k}]"),
        [r, c, ..] => format!("[[{element}; {c}]; {r}]"),
    }
}

/// An argument of type `value`: arrays by reference, scalars by value.
fn argument(value: String, dims: &[String]) -> String {
    if dims.is_empty() { value } else { format!("&{value}") }
}

/// A port's dimensions: a 1 x 1 port is a scalar, an r x 1 port a vector.
fn port_dims(port: &Port) -> Vec<String> {
    match port.shape {
        [1, 1] => vec![],
        [r, 1] => vec![r.to_string()],
        [r, c] => vec![r.to_string(), c.to_string()],
    }
}

/// A generic trait kind's dimensions, with the joint count spelled `n`.
fn kind_dims(kind: Kind, n: &str) -> Vec<String> {
    match kind {
        Kind::Scalar => vec![],
        Kind::Vector => vec![n.to_owned()],
        Kind::Matrix => vec![n.to_owned(), n.to_owned()],
        Kind::Rows(k) => vec![n.to_owned(), k.to_string()],
    }
}

/// The floating-point type a function is printed in: every port, work slot and literal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scalar {
    /// Double precision: the arm crate's functions and its `Arm` impl.
    F64,
    /// Single precision: the arm crate's `single` module (cargo feature `f32`).
    F32,
    /// Two f64 lanes, one plant each: the arm crate's `lanes` module (cargo feature `lanes`).
    F64x2,
}

impl Scalar {
    /// The Rust type.
    pub fn name(self) -> &'static str {
        match self {
            Scalar::F64 => "f64",
            Scalar::F32 => "f32",
            Scalar::F64x2 => "F64x2",
        }
    }

    /// The zero a work slot starts from.
    pub fn zero(self) -> String {
        match self {
            Scalar::F64x2 => "F64x2::splat(0.0)".to_owned(),
            _ => format!("0.0_{}", self.name()),
        }
    }

    /// The value an output buffer starts from: −0.0. The IR writes every output element exactly
    /// once (`ir::validate`), so it is never returned; its bytes are not all zero, so LLVM fills
    /// a buffer with inline vector stores rather than a call of `memset` (which glibc serves with
    /// `rep stosb` from 2 KiB on, the size of three 10 × 10 matrices).
    pub fn unwritten(self) -> String {
        match self {
            Scalar::F64x2 => "F64x2::splat(-0.0)".to_owned(),
            _ => format!("-0.0_{}", self.name()),
        }
    }

    /// A literal of this type for the IR's `x`: in f32, `x` rounded once (to nearest) and printed
    /// in the shortest digits that parse back to that f32.
    pub fn literal(self, x: f64) -> String {
        match self {
            Scalar::F64x2 => format!("F64x2::splat({})", f64_literal(x)),
            Scalar::F64 => f64_literal(x),
            #[allow(clippy::cast_possible_truncation)]
            Scalar::F32 => format!("{:?}_f32", x as f32),
        }
    }

    /// The name of a `libm` function in this type (`sqrt` → `sqrtf` in f32).
    pub fn libm(self, name: &str) -> String {
        match self {
            Scalar::F64x2 => name.to_owned(),
            Scalar::F64 => name.to_owned(),
            Scalar::F32 => format!("{name}f"),
        }
    }
}

/// The value type of a port.
pub fn port_value(port: &Port, scalar: Scalar) -> String {
    array_type(scalar.name(), &port_dims(port))
}

/// The argument type of a port.
pub fn port_argument(port: &Port, scalar: Scalar) -> String {
    let dims = port_dims(port);
    argument(array_type(scalar.name(), &dims), &dims)
}

/// The value type of a trait kind, with the joint count spelled `n`.
pub fn kind_value(kind: Kind, n: &str) -> String {
    array_type("f64", &kind_dims(kind, n))
}

/// The argument type of a trait kind.
pub fn kind_argument(kind: Kind, n: &str) -> String {
    let dims = kind_dims(kind, n);
    argument(array_type("f64", &dims), &dims)
}

/// A trait constant's type of `element`, with the joint count spelled `n`.
pub fn kind_of(element: &str, kind: Kind, n: &str) -> String {
    array_type(element, &kind_dims(kind, n))
}

/// A Rust `f64` literal that parses back to exactly `x` (shortest round-trip form).
pub fn f64_literal(x: f64) -> String {
    // Debug prints the shortest digits that round-trip, always with a '.' or an exponent.
    format!("{x:?}_f64")
}
