{% for line in banner %}//! {{ line }}
{% endfor -%}
//!
//! Every arm's `hinfgen` commands, each compiled in the arm's own crate under `arms/`, for the
//! `hinfgen` binary.

/// The arms' entries, in the order of their IR files.
pub static ARMS: &[&hinfgen_cli::Entry] = &[{% for a in arms %}&{{ a.entry_lib }}::ENTRY, {% endfor %}];
