//! The certificate against the simulation: per battery law γ*, the worst measured ratio, the
//! √r u share and the frozen-configuration gain.

use hinfgen_sim::{Integrator, Law, Scenario, analysis, simulate};
use hinfgen_study::{AMPLITUDE_FLOOR, Amplitude, Battery, BatteryResult, TorqueScale};

use crate::doc::{Table, num, tuple};
use crate::notes::put;
use hinfgen_sim::Arm;

use crate::notes::Values;
use crate::part::{Block, Input, Part};

/// The certificate table and its `certificate.<k>.*` values (every battery law's keys, filled in
/// when the battery ran).
pub fn section<A: Arm<N>, const N: usize>(input: &Input<'_, A, N>, values: &mut Values) -> Result<Vec<Part>, String> {
    let Input { study, battery, .. } = *input;
    let f = &study.file;
    let b = Battery::new::<A>(&study.trajectory, study.td, Some(study));
    let signals = &b.signals;
    let at = Some(A::BETA_STAR_AT);
    // The battery's laws, in its order (see `hinfgen_study::run_battery`).
    let laws = Law::battery(f.battery.as_ref().map_or(&[][..], |b| &b.r));
    let mut certificate = None;
    let mut violations = 0;
    // Every battery law's keys exist; the battery fills them in when it ran.
    for k in 0..laws.len() {
        for key in ["gamma", "worst_ratio", "margin", "u_share_pct", "frozen_gain", "tightness"] {
            values.insert(format!("certificate.{k}.{key}"), None);
        }
    }
    if !battery.is_empty() {
        let mut head = ["law", "γ* (certified)", "worst measured ratio", "worst signal", "margin γ*/ratio"]
            .map(str::to_owned)
            .to_vec();
        head.extend(
            ["share of ‖z‖² from √r u at the worst signal", "frozen-configuration gain", "frozen gain / γ*"]
                .map(str::to_owned),
        );
        let mut table = Table { head, rows: Vec::new() };
        let mut names: Vec<&str> = battery.iter().map(|b| b.law.as_str()).collect();
        names.dedup();
        for (k, name) in names.iter().enumerate() {
            let mine: Vec<&BatteryResult> = battery.iter().filter(|b| b.law == *name).collect();
            violations += mine.iter().filter(|b| b.ratio > b.gamma).count();
            let Some(worst) = mine.iter().copied().max_by(|a, b| a.ratio.total_cmp(&b.ratio)) else { continue };
            let Some(law) = laws.iter().find(|l| l.label() == *name) else {
                return Err(format!("{}: battery law {name:?} is not one of the study's", study.path));
            };
            // Re-run the worst signal to split ‖z‖ into ‖W x‖ and ‖√r u‖.
            let Some((_, disturbances, friction)) = signals.iter().find(|(s, _, _)| *s == worst.signal) else {
                return Err(format!("{}: battery signal {:?} is unknown", study.path, worst.signal));
            };
            let scenario = Scenario {
                trajectory: study.trajectory.clone(),
                law: *law,
                design: study.design::<A>(),
                precision: hinfgen_sim::Precision::F64,
                friction: *friction,
                disturbances: disturbances.clone(),
                plant: A::NOMINAL,
                effort: b.effort,
                initial_error: [0.0; N],
                horizon: f.horizon,
                integrator: Integrator::Rk4 { h: f.step },
                sample_period: None,
                bound: 1e3,
                limits: hinfgen_sim::Limits::of::<A>(),
                hard_stops: None,
            };
            let run = simulate::<A, N>(&scenario).map_err(|e| format!("{}: battery re-run: {e}", study.path))?;
            let again = run.metrics.attenuation();
            if (again - worst.ratio).abs() > 1e-9 * worst.ratio {
                return Err(format!(
                    "{}: the battery's {name} / {} gave {:e}, its re-run {again:e}: the battery must use the study's horizon and step",
                    study.path, worst.signal, worst.ratio
                ));
            }
            // ‖z‖² = ‖W x‖² + ‖√r u‖²: the share of ‖z‖² that the auxiliary input carries.
            let share = if run.metrics.z_l2 > 0.0 { (run.metrics.z_u_l2 / run.metrics.z_l2).powi(2) } else { 0.0 };
            let frozen = at.and_then(|q| analysis::frozen_gain::<A, N>(*law, &study.design::<A>(), &q));
            let key = format!("certificate.{k}");
            put(values, format!("{key}.gamma"), worst.gamma);
            put(values, format!("{key}.worst_ratio"), worst.ratio);
            put(values, format!("{key}.margin"), worst.gamma / worst.ratio);
            put(values, format!("{key}.u_share_pct"), 100.0 * share);
            if let Some(g) = frozen {
                put(values, format!("{key}.frozen_gain"), g);
                put(values, format!("{key}.tightness"), g / worst.gamma);
            }
            table.rows.push(vec![
                (*name).to_owned(),
                num(worst.gamma),
                num(worst.ratio),
                worst.signal.clone(),
                num(worst.gamma / worst.ratio),
                format!("{} %", num(100.0 * share)),
                frozen.map_or("–".into(), num),
                frozen.map_or("–".into(), |g| num(g / worst.gamma)),
            ]);
        }
        certificate = Some(table);
    }
    let certificate_intro = if battery.is_empty() {
        "The certificate assumes the plant is the controller's model and that no torque saturates. This study runs no \
         battery (no `[battery]` table, or `--no-battery`)."
            .to_owned()
    } else {
        format!(
            "The certificate assumes the plant is the controller's model and that no torque saturates: a run that hits \
             an effort limit is outside what γ* promises. Battery of {} disturbance signals per law (constants, steps, \
             sinusoids 0.3–10 Hz, chirps, seeded random signals, T_d plus each friction model), zero initial error, RK4 \
             at h = {} s over {} s; ratio = ‖z‖₂/‖w‖₂ with z = [W x; √r u]. The constants and steps follow T_d{}; \
             the other signals have amplitude {} N·m per joint: {}.",
            signals.len(),
            f.step,
            f.horizon,
            if study.td.iter().all(|x| *x == 0.0) {
                " (the amplitude on every joint: the study gives no T_d)"
            } else {
                ""
            },
            num(b.amplitude.value),
            amplitude_text(&b.amplitude)
        )
    };
    let certificate_outro = format!(
        "Violations of ‖z‖₂ ≤ γ*‖w‖₂: {violations}. The share is ‖√r u‖²/‖z‖² at the worst signal \
         (‖z‖² = ‖W x‖² + ‖√r u‖²): how much of the measured ratio is the auxiliary input's own cost rather \
         than tracking error. The frozen-configuration gain is the H∞ norm of the \
         error system with M frozen at β*'s maximiser q = {} rad (frequency sweep with golden-section refinement): \
         a worst-case gain the bound must cover, so frozen gain / γ* near 1 means the bound is tight there, whatever \
         margin the battery's signals leave.",
        at.map_or("–".into(), |q| tuple(&q))
    );
    let mut blocks = vec![Block::Text(certificate_intro)];
    if let Some(table) = certificate {
        blocks.extend([Block::Table(table), Block::Text(certificate_outro)]);
    }
    Ok(vec![Part { title: Some("The certificate against the simulation".to_owned()), blocks, figures: Vec::new() }])
}

/// Where the battery's amplitude comes from, in words.
fn amplitude_text(a: &Amplitude) -> String {
    let scale = match a.kind {
        TorqueScale::Gravity => "the largest gravity torque of the model at the reference's start and end",
        TorqueScale::Effort => "the largest effort limit (the model has no gravity torque at the reference's ends)",
        TorqueScale::Inertia => {
            "the largest diagonal entry of M(q) at the reference's ends times 1 rad/s² (no gravity torque there and \
             no effort limit)"
        }
    };
    let floor = format!("{} % of {scale} ({} N·m)", num(100.0 * AMPLITUDE_FLOOR), num(a.scale));
    if a.from_td {
        format!("the largest |T_d| of the study, at least its floor of {floor}, which scales the battery with the arm")
    } else {
        format!(
            "the floor of {floor}, which is larger than the largest |T_d| of the study and scales the battery with the arm"
        )
    }
}
