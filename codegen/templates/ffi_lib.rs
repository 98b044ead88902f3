{% for line in banner %}//! {{ line }}
{% endfor -%}
//!
//! The C ABI of hinfgen's generated arms: one `extern "C"` function per generated function and
//! `*_param` twin of every arm, `hinfgen_<arm>_<function>`, and a per-arm controller struct
//! with `_init` and `_update`. `include/hinfgen.h` declares exactly these symbols and
//! `include/hinfgen.hpp` wraps them for C++17; all three are rendered from the IR by one codegen
//! run.
//!
//! Arrays are passed by pointer, flat and row-major: an n-vector is n doubles, an n x n matrix
//! n * n doubles with element (i, j) at i * n + j, a parameter of k values per joint n * k
//! doubles. Scalars are passed by value; outputs come last. Every function returns a status
//! (`HINFGEN_OK` = 0, else the first problem found) and writes its outputs only on success,
//! after it has read every input, so an output may alias an input.
//!
//! No panic can cross the boundary: every pointer is checked (non-null, 8-byte aligned) before
//! it is read; the generated functions index fixed-size arrays by constants only, which rustc
//! checks at compile time; this crate has no integer arithmetic and denies explicit panics,
//! indexing, `unwrap`, `expect`, `unreachable!`, `todo!` and `unimplemented!` (the lints below);
//! and `make realtime` checks that no function the control update can reach is a panic path.
//! Were a callee to unwind anyway, rustc's guard on every `extern "C"` function aborts instead.
//! `#![no_std]` keeps `Vec`, `Box` and `String` out of scope, so nothing here can allocate;
//! `std` is linked only because a static or shared library needs its panic runtime.
//!
//! `unsafe` is allowed in this crate alone of the workspace's libraries (besides `math`'s
//! intrinsics): the ABI is raw pointers, and each is dereferenced only behind the checks of
//! `input` and `output`, or written once after them.
#![no_std]
#![deny(
    clippy::panic,
    clippy::indexing_slicing,
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::unreachable,
    clippy::todo,
    clippy::unimplemented,
    clippy::std_instead_of_core,
    clippy::alloc_instead_of_core
)]
// The ABI is raw pointers: every dereference is behind the checks of `input` and `output`.
#![allow(unsafe_code)]
#![allow(clippy::too_many_arguments, clippy::similar_names)]

extern crate std;

{% for a in arms -%}
/// {{ a.summary }}
pub mod {{ a.module }};
{% endfor %}

{% for (name, value, doc) in common.statuses -%}
/// Status `{{ name }}`: {{ doc }}.
pub const {{ name.trim_start_matches("HINFGEN_") }}: i32 = {{ value }};
{% endfor %}

{% for (name, value, doc) in common.laws -%}
/// The controller law `{{ name }}`: {{ doc }}
pub const {{ name.trim_start_matches("HINFGEN_") }}: i32 = {{ value }};
{% endfor %}

/// A pointer argument as a reference, if it is non-null and aligned.
///
/// # Safety
///
/// A non-null, aligned `p` must point to a valid `T` that nothing writes during the call.
#[inline(always)]
unsafe fn input<'a, T>(p: *const T) -> Result<&'a T, i32> {
    if p.is_null() {
        return Err(ERR_NULL);
    }
    if !p.is_aligned() {
        return Err(ERR_ALIGN);
    }
    // SAFETY: non-null and aligned here; valid by the caller's contract.
    Ok(unsafe { &*p })
}

/// An output pointer, if it is non-null and aligned; it is written only after every check.
#[inline(always)]
fn output<T>(p: *mut T) -> Result<*mut T, i32> {
    if p.is_null() {
        return Err(ERR_NULL);
    }
    if !p.is_aligned() {
        return Err(ERR_ALIGN);
    }
    Ok(p)
}

/// The status of a call's body.
#[inline(always)]
fn status(body: impl FnOnce() -> Result<(), i32>) -> i32 {
    match body() {
        Ok(()) => OK,
        Err(code) => code,
    }
}

/// `tau` clipped to [-effort, effort] per joint; an effort that is not > 0 (or NaN) is an error.
/// A NaN torque stays NaN.
#[inline(always)]
fn saturate<const N: usize>(mut tau: [f64; N], effort: &[f64; N]) -> Result<[f64; N], i32> {
    for (t, e) in tau.iter_mut().zip(effort) {
        // f64::clamp is not used: it panics on a NaN bound.
        if e.is_nan() || *e <= 0.0 {
            return Err(ERR_EFFORT);
        }
        if *t > *e {
            *t = *e;
        } else if *t < -*e {
            *t = -*e;
        }
    }
    Ok(tau)
}
