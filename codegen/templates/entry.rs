{% for line in banner %}//! {{ line }}
{% endfor -%}
//!
//! The `hinfgen` commands compiled for one arm. {{ arm.summary }} A crate of its
//! own, so that a changed arm recompiles this entry and the arm's generated crate alone.

/// The commands of arm `{{ arm.module }}`, for `hinfgen_cli::main`.
pub static ENTRY: hinfgen_cli::Entry = hinfgen_cli::entry::<{{ arm.lib }}::{{ arm.type_name }}, {{ arm.n }}>();
