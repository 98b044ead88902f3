//! The frozen-configuration linear analysis: per controller and plant, the H∞ norm of the loop
//! frozen along the reference against γ*, its poles, each joint's disk margin and where it is
//! smallest, the same for the sampled loop under `control_period`, and a σ plot per controller.

use hinfgen_sim::Arm;
use hinfgen_sim::linear::{C64, Margins};
use hinfgen_study::frozen::{CONFIGURATIONS, Frozen, PlantKind, Point, frozen_analysis};

use crate::doc::{Figure, Panel, Series, Table, joint_title, num, tuple};
use crate::notes::{Values, put};
use crate::part::{Block, Input, Part};

/// "a ± bj".
fn complex(z: C64) -> String {
    if z.im == 0.0 {
        num(z.re)
    } else {
        format!("{} {} {}j", num(z.re), if z.im < 0.0 { "−" } else { "+" }, num(z.im.abs()))
    }
}

/// "α = 0.8 (gain 0.43–2.3, phase ±43.6°)".
fn margin_text(m: &Margins) -> String {
    format!(
        "α = {} (gain {}–{}, phase ±{}°)",
        num(m.alpha),
        num(m.gain.0),
        if m.gain.1.is_finite() { num(m.gain.1) } else { "∞".to_owned() },
        num(m.phase_deg)
    )
}

fn key<const N: usize>(f: &Frozen<N>) -> String {
    format!("linear.{}.{}", f.controller, f.plant.key())
}

/// The analysis of every controller, its tables and σ figure; its values are
/// `linear.<controller>.<nominal|plant>.{norm, gamma, alpha, sampled_alpha}`.
pub fn section<A: Arm<N>, const N: usize>(input: &Input<'_, A, N>, values: &mut Values) -> Result<Vec<Part>, String> {
    let study = input.study;
    let frozen = frozen_analysis::<A, N>(study).map_err(|e| e.to_string())?;
    let label = |name: &str| {
        study.file.controllers.iter().find(|c| c.name == name).map_or_else(|| name.to_owned(), |c| c.label.clone())
    };
    let sampled = study.file.control_period;
    let mut head: Vec<String> = [
        "controller",
        "plant",
        "γ*",
        "largest ‖w → W x‖∞",
        "largest ‖w → z‖∞ (at t)",
        "slowest pole [1/s]",
        "smallest disk margin",
    ]
    .map(str::to_owned)
    .to_vec();
    if let Some(dt) = sampled {
        head.extend([
            format!("sampled at {} s: largest \\|z\\| of a pole", num(dt)),
            "sampled: smallest disk margin".to_owned(),
        ]);
    }
    let mut summary = Table { head, rows: Vec::new() };
    let mut joints = Table {
        head: ["controller", "plant"]
            .map(str::to_owned)
            .into_iter()
            .chain((0..N).map(|j| joint_title::<A, N>(j)))
            .collect(),
        rows: Vec::new(),
    };
    for f in &frozen {
        let k = key(f);
        let worst = f.worst_performance().ok_or("the frozen analysis has no configuration")?;
        let largest_error =
            f.points.iter().map(|p| p.weighted_error.map_or(f64::INFINITY, |x| x.0)).fold(0.0_f64, f64::max);
        let norm = worst.performance.map_or(f64::INFINITY, |x| x.0);
        let slowest = f.points.iter().map(|p| p.poles[0]).max_by(|a, b| a.re.total_cmp(&b.re)).unwrap_or_default();
        let smallest = f.smallest_margins();
        let (jmin, (pmin, mmin)) = smallest
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.1.alpha.total_cmp(&b.1.1.alpha))
            .ok_or("the frozen analysis has no joint")?;
        put(values, format!("{k}.norm"), norm);
        put(values, format!("{k}.gamma"), f.gamma);
        put(values, format!("{k}.alpha"), mmin.alpha);
        let mut row = vec![
            label(&f.controller),
            f.plant.label().to_owned(),
            num(f.gamma),
            num(largest_error),
            format!("{} ({} s)", num(norm), num(worst.t)),
            complex(slowest),
            format!("{}: joint {}, t = {} s", margin_text(mmin), jmin + 1, num(pmin.t)),
        ];
        if sampled.is_some() {
            let radius = f
                .points
                .iter()
                .filter_map(|p| p.sampled.as_ref())
                .map(|s| s.poles.iter().map(|z| z.norm()).fold(0.0, f64::max))
                .fold(0.0, f64::max);
            let small = f.smallest_sampled_margins();
            let text = small.iter().enumerate().min_by(|a, b| a.1.1.alpha.total_cmp(&b.1.1.alpha)).map_or(
                "–".to_owned(),
                |(j, (p, m))| {
                    put(values, format!("{k}.sampled_alpha"), m.alpha);
                    format!("{}: joint {}, t = {} s", margin_text(m), j + 1, num(p.t))
                },
            );
            row.extend([num(radius), text]);
        }
        summary.rows.push(row);
        let mut cells = vec![label(&f.controller), f.plant.label().to_owned()];
        cells.extend(
            smallest.iter().map(|(p, m)| format!("{} at t = {} s, q = {}", margin_text(m), num(p.t), tuple(&p.q))),
        );
        joints.rows.push(cells);
    }
    let jacobians = if frozen.iter().all(|f| f.generated) {
        "from the generated closed-loop Jacobians (`closed_loop_*_jacobian`)"
    } else if frozen.iter().any(|f| f.generated) {
        "from the generated closed-loop Jacobians, and by central differences of the law and the plant for a \
         controller whose model is not the arm's"
    } else {
        "by central differences of the law and the plant"
    };
    let intro = format!(
        "Each controller's loop linearised about its reference at {CONFIGURATIONS} instants evenly spaced over the \
         motion (the configuration frozen there), {jacobians}: the plant δẋ = A δx + B (δτ + w) with \
         B = [0; M_p⁻¹], under the law's feedback δτ = K δx. The torque disturbance w enters like the \
         certificate's; z = [W x; √r u]. For the nominal plant the certificate predicts ‖w → z‖∞ ≤ γ* at every \
         configuration. Disk margins are balanced (skew 0), loop at a time: broken at one joint's torque with the \
         others closed, α = 1/‖S − ½‖∞; the gain range and phase are what α guarantees.{}",
        sampled.map_or(String::new(), |dt| format!(
            " Sampled: the plant held by a zero-order hold between the controller's samples every {} s \
             (Φ = e^(A T), Γ = ∫ e^(A s) ds B), the same feedback at the samples; stable when every pole has \
             |z| < 1, margins on the unit circle up to the Nyquist frequency.",
            num(dt)
        ))
    );
    let panels: Vec<Panel> = frozen
        .iter()
        .filter(|f| f.plant == PlantKind::Nominal)
        .map(|f| sigma_panel(f, &label(&f.controller)))
        .collect();
    let figure = Figure {
        stem: "frozen_sigma".to_owned(),
        title: "σ_max of w → W x of the loop frozen along the reference (nominal plant), and γ*".to_owned(),
        columns: panels.len().min(2),
        panels,
    };
    Ok(vec![Part {
        title: Some("Linear analysis at frozen configurations".to_owned()),
        blocks: vec![
            Block::Text(intro),
            Block::Table(summary),
            Block::Text("Each joint's smallest disk margin over the configurations, and where:".to_owned()),
            Block::Table(joints),
        ],
        figures: vec![figure],
    }])
}

/// σ_max of w → W x over log₁₀ ω, one line per configuration; γ* and σ_max of w → z at the
/// configuration with the largest ‖w → z‖∞ as the reference lines.
fn sigma_panel<const N: usize>(f: &Frozen<N>, label: &str) -> Panel {
    let line = |p: &Point<N>| {
        Series::line(
            format!("t = {} s", num(p.t)),
            f.omega.iter().zip(&p.sigma).filter(|(_, s)| s.is_finite()).map(|(w, s)| (w.log10(), *s)).collect(),
        )
    };
    let (lo, hi) = (f.omega[0].log10(), f.omega[f.omega.len() - 1].log10());
    Panel {
        title: label.to_owned(),
        x: "log₁₀ ω [rad/s]".to_owned(),
        y: "σ_max".to_owned(),
        series: f.points.iter().map(line).collect(),
        references: std::iter::once(Series::line("γ*", vec![(lo, f.gamma), (hi, f.gamma)]))
            .chain(f.worst_performance().map(|p| {
                Series::line(
                    "w → z = [W x; √r u], worst t",
                    f.omega
                        .iter()
                        .zip(&p.sigma_performance)
                        .filter(|(_, s)| s.is_finite())
                        .map(|(w, s)| (w.log10(), *s))
                        .collect(),
                )
            }))
            .collect(),
    }
}
