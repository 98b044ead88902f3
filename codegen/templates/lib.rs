{% for line in banner %}//! {{ line }}
{% endfor -%}
//!
//! Dynamics and tracking controllers of every arm in `{{ arm_dir }}`. Each arm is a crate of its
//! own (`arms/<arm>`), re-exported here as a module behind the cargo feature of its name (all on
//! by default), so a changed or new arm recompiles that arm's crate alone. What the arms share,
//! the [`Arm`] trait, the parameter and design structs and [`math`], is the crate `base`, also
//! re-exported here. Each function is straight-line code: no allocation, no loops, no panicking
//! paths; [`math`] for sin, cos and the fused multiply–add, `libm` for the other transcendental
//! functions.
#![no_std]
#![deny(unsafe_code)]

pub use {{ base_lib }}::*;

{% for a in arms -%}
/// {{ a.summary }}
#[cfg(feature = "{{ a.module }}")]
pub use {{ a.lib }} as {{ a.module }};
{% endfor %}

/// The module names of the arms compiled in, in order.
pub const ARMS: &[&str] = &[{% for a in arms %}#[cfg(feature = "{{ a.module }}")] "{{ a.module }}", {% endfor %}];
