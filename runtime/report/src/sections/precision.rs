//! Single precision: each controller with `precision = "f32"` beside the f64 controller of the
//! same law and gains, on every case: how much the tracking error changes.

use hinfgen_sim::Arm;
use hinfgen_study::{PrecisionKind, RunResult};

use crate::doc::{Table, num};
use crate::notes::{Values, put};
use crate::part::{Block, Input, Part};

/// What one pair of runs (f64, f32) gives: max |e| over joints and time, the RMS of ‖e‖₂ over
/// the horizon, and the largest ‖q_f32(t) − q_f64(t)‖∞ and ‖τ_f32(t) − τ_f64(t)‖∞.
struct Pair {
    max_e: [f64; 2],
    rms_e: [f64; 2],
    max_dq: f64,
    max_dtau: f64,
}

fn pair<const N: usize>(f64_run: &RunResult<N>, f32_run: &RunResult<N>) -> Pair {
    let (a, b) = (&f64_run.run, &f32_run.run);
    let max_e = |m: &hinfgen_sim::Metrics<N>| m.max_e.iter().copied().fold(0.0, f64::max);
    let rms_e = |m: &hinfgen_sim::Metrics<N>| m.rms_e.iter().map(|x| x * x).sum::<f64>().sqrt();
    let apart = |x: &[f64; N], y: &[f64; N]| x.iter().zip(y).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
    let samples = a.samples.iter().zip(&b.samples);
    Pair {
        max_e: [max_e(&a.metrics), max_e(&b.metrics)],
        rms_e: [rms_e(&a.metrics), rms_e(&b.metrics)],
        max_dq: samples.clone().map(|(x, y)| apart(&x.q, &y.q)).fold(0.0, f64::max),
        max_dtau: samples.map(|(x, y)| apart(&x.tau, &y.tau)).fold(0.0, f64::max),
    }
}

/// The single-precision table and its `<controller>.<case>.f32_*` values, for the f32
/// controllers; no section without one.
pub fn section<A: Arm<N>, const N: usize>(input: &Input<'_, A, N>, values: &mut Values) -> Result<Vec<Part>, String> {
    let Input { runs, .. } = *input;
    let head = [
        "controller (f32)",
        "beside (f64)",
        "case",
        "max \\|e\\| f64 [rad]",
        "max \\|e\\| f32 [rad]",
        "f32 − f64 [rad]",
        "RMS ‖e‖ f64 [rad]",
        "RMS ‖e‖ f32 [rad]",
        "f32 − f64 [rad]",
        "max ‖q_f32 − q_f64‖∞ [rad]",
        "max ‖τ_f32 − τ_f64‖∞ [N m]",
    ];
    let mut table = Table { head: head.iter().map(|h| (*h).to_owned()).collect(), rows: Vec::new() };
    let mut alone = Vec::new();
    // The largest change f32 makes, over the pairs: of max |e| (and relative to it), of the RMS.
    let (mut worst_max, mut worst_rel, mut worst_rms) = (0.0_f64, 0.0_f64, 0.0_f64);
    for r in runs.iter().filter(|r| r.controller.precision == PrecisionKind::F32) {
        let twin = runs.iter().find(|t| {
            t.controller.precision == PrecisionKind::F64
                && t.case.name == r.case.name
                && t.controller.same_law_as(&r.controller)
        });
        let Some(t) = twin else {
            if !alone.contains(&r.controller.label) {
                alone.push(r.controller.label.clone());
            }
            continue;
        };
        let p = pair(t, r);
        worst_max = worst_max.max((p.max_e[1] - p.max_e[0]).abs());
        worst_rel = worst_rel.max((p.max_e[1] - p.max_e[0]).abs() / p.max_e[0]);
        worst_rms = worst_rms.max((p.rms_e[1] - p.rms_e[0]).abs());
        let key = format!("{}.{}", r.controller.name, r.case.name);
        put(values, format!("{key}.f32_max_e_diff"), p.max_e[1] - p.max_e[0]);
        put(values, format!("{key}.f32_rms_e_diff"), p.rms_e[1] - p.rms_e[0]);
        put(values, format!("{key}.f32_max_dq"), p.max_dq);
        put(values, format!("{key}.f32_max_dtau"), p.max_dtau);
        table.rows.push(vec![
            r.controller.label.clone(),
            t.controller.label.clone(),
            r.case.label.clone(),
            num(p.max_e[0]),
            num(p.max_e[1]),
            num(p.max_e[1] - p.max_e[0]),
            num(p.rms_e[0]),
            num(p.rms_e[1]),
            num(p.rms_e[1] - p.rms_e[0]),
            num(p.max_dq),
            num(p.max_dtau),
        ]);
    }
    if table.rows.is_empty() && alone.is_empty() {
        return Ok(Vec::new());
    }
    let mut blocks = vec![Block::Text(
        "A controller with `precision = \"f32\"` runs the arm crate's single-precision law (its module `single`, \
         the code a microcontroller with a single-precision FPU runs): the state, the reference and the gains \
         rounded once to f32, every operation in f32, the torque widened to f64 for the f64 plant. Each is set \
         beside the f64 controller of the same law, weight and gains, on the same case: max |e| over the joints \
         and the horizon, the RMS of ‖e‖₂ over the horizon, their difference f32 − f64, and how far apart the \
         two runs' joint positions and applied torques get at the same time."
            .to_owned(),
    )];
    if !table.rows.is_empty() {
        blocks.push(Block::Text(format!(
            "Over these {} pairs of runs, f32 changes max |e| by at most {} rad ({} of the f64 value) and the RMS of \
             ‖e‖ by at most {} rad.",
            table.rows.len(),
            num(worst_max),
            num(worst_rel),
            num(worst_rms)
        )));
        blocks.push(Block::Table(table));
    }
    if !alone.is_empty() {
        blocks.push(Block::Text(format!(
            "No f64 controller of the same law and gains stands beside {}; add one to compare.",
            alone.join(", ")
        )));
    }
    Ok(vec![Part { title: Some("Single precision".to_owned()), blocks, figures: Vec::new() }])
}
