{% for line in banner %}//! {{ line }}
{% endfor -%}
//!
//! Dynamics and tracking controllers of every arm in `{{ arm_dir }}`, one module per arm. Each
//! function is straight-line code: no allocation, no loops, no panicking paths, `libm` for the
//! transcendental functions.
#![no_std]
#![forbid(unsafe_code)]
// The generated code is reviewed through snapshots, not written by hand: these style lints
// would only ask for different spellings of the same arithmetic.
#![allow(clippy::approx_constant, clippy::assign_op_pattern, clippy::too_many_arguments, clippy::unreadable_literal)]

{% for a in arms -%}
/// {{ a.summary }}
pub mod {{ a.module }};
{% endfor %}

/// The module names of all arms, in order.
pub const ARMS: &[&str] = &[{% for a in arms %}"{{ a.module }}", {% endfor %}];

