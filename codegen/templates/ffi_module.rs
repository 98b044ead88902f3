{% for line in banner %}//! {{ line }}
{% endfor -%}
//!
//! {{ a.summary }} The C ABI of `hinfgen_generated::{{ a.module }}`: the functions take flat
//! row-major arrays ({{ a.n }} joints) and return a status (`crate::OK` = 0).
#![allow(non_upper_case_globals)]

use hinfgen_generated::{{ a.module }} as arm;

/// Number of joints.
pub const N: usize = {{ a.n }};
{% for s in a.statics %}
/// {{ s.doc }}
#[unsafe(no_mangle)]
pub static {{ s.symbol }}: {{ s.rust_ty }} = arm::{{ s.name }};
{% endfor %}
{% for f in a.functions %}
/// {{ f.summary }}
///
{% for arg in f.args %}/// * `{{ arg.name }}`: {{ arg.doc }}
{% endfor %}///
/// # Safety
///
/// Each pointer is null (the call returns `crate::ERR_NULL`) or points to as many valid,
/// 8-byte aligned doubles as its shape says; input arrays are not written during the call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn {{ f.symbol }}({% for arg in f.args %}{{ arg.name }}: {{ arg.rust_ty }}, {% endfor %}) -> i32 {
    crate::status(|| {
{% for line in f.body %}        {{ line }}
{% endfor %}    })
}
{% endfor %}
/// The controller of arm `{{ a.module }}` (C: `hinfgen_{{ a.module }}_controller`): the design the
/// laws take, the effort limits and the law. `hinfgen_{{ a.module }}_controller_init` fills it with
/// the arm file's design; any field may be changed afterwards.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Controller {
{% for fld in a.fields %}    /// {{ fld.doc }}.
    pub {{ fld.name }}: {{ fld.rust_ty }},
{% endfor %}    /// Which law `_update` runs: one of the `crate::LAW_*` values.
    pub law: i32,
}

impl Controller {
    /// The arm file's design, the arm's effort limits and the law `crate::{{ a.default_law }}`.
    pub const DEFAULT: Controller = Controller {
{% for fld in a.fields %}        {{ fld.name }}: {{ fld.rust_default }},
{% endfor %}        law: crate::{{ a.default_law }},
    };
}

/// Fills `*ctrl` with [`Controller::DEFAULT`].
///
/// # Safety
///
/// `ctrl` is null (the call returns `crate::ERR_NULL`) or points to writable, aligned memory
/// for one controller.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn hinfgen_{{ a.module }}_controller_init(ctrl: *mut Controller) -> i32 {
    crate::status(|| {
        let ctrl = crate::output(ctrl)?;
        unsafe { ctrl.write(Controller::DEFAULT) };
        Ok(())
    })
}

/// The size of [`Controller`] in bytes, for a C program to check its header against the library.
#[unsafe(no_mangle)]
pub extern "C" fn hinfgen_{{ a.module }}_controller_size() -> usize {
    core::mem::size_of::<Controller>()
}

/// One control update: the law `ctrl.law` at the measured state (`q`, `qd`) and the reference
/// (`q_ref`, `qd_ref`, `qdd_ref`) with the controller's design, each joint's torque saturated at
/// +-`ctrl.effort`, written to `tau` [N m] ({{ a.n }} values each).
///
/// # Safety
///
/// As for every function of this module: each pointer is null or points to a valid, aligned
/// controller or {{ a.n }} doubles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn hinfgen_{{ a.module }}_controller_update(
    ctrl: *const Controller,
    q: *const [f64; {{ a.n }}],
    qd: *const [f64; {{ a.n }}],
    q_ref: *const [f64; {{ a.n }}],
    qd_ref: *const [f64; {{ a.n }}],
    qdd_ref: *const [f64; {{ a.n }}],
    tau: *mut [f64; {{ a.n }}],
) -> i32 {
    crate::status(|| {
        let c = unsafe { crate::input(ctrl) }?;
        let q = unsafe { crate::input(q) }?;
        let qd = unsafe { crate::input(qd) }?;
        let q_ref = unsafe { crate::input(q_ref) }?;
        let qd_ref = unsafe { crate::input(qd_ref) }?;
        let qdd_ref = unsafe { crate::input(qdd_ref) }?;
        let tau = crate::output(tau)?;
        let raw = match c.law {
{% for l in a.laws %}            crate::{{ l.constant }} => {{ l.call }},
{% endfor %}            _ => return Err(crate::ERR_LAW),
        };
        let saturated = crate::saturate(raw, &c.effort)?;
        unsafe { tau.write(saturated) };
        Ok(())
    })
}
