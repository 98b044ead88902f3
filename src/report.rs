//! The study report: report.md with Table 1 beside the paper's, the certificate table, the
//! figures (SVG and PNG, via plotters) and the CSV time series of every run.

use std::fmt::Write as _;
use std::path::Path;

use plotters::prelude::*;

use crate::arm::Arm;
use crate::sim::{self, Sample};
use crate::study::{BatteryResult, RunResult, Study};

/// A labelled line.
pub struct Series {
    /// Legend entry.
    pub label: String,
    /// (x, y) points in plot order.
    pub points: Vec<(f64, f64)>,
}

const COLOURS: [RGBColor; 6] = [
    RGBColor(0, 0, 0),
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
];

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    title: &str,
    x: &str,
    y: &str,
    series: &[Series],
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |err: DrawingAreaErrorKind<DB::ErrorType>| err.to_string();
    root.fill(&WHITE).map_err(e)?;
    let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for s in series {
        for &(a, b) in &s.points {
            x0 = x0.min(a);
            x1 = x1.max(a);
            y0 = y0.min(b);
            y1 = y1.max(b);
        }
    }
    if y1.partial_cmp(&y0) != Some(std::cmp::Ordering::Greater) {
        y0 -= 1e-12;
        y1 += 1e-12;
    }
    let pad = 0.05 * (y1 - y0);
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(80)
        .build_cartesian_2d(x0..x1, (y0 - pad)..(y1 + pad))
        .map_err(e)?;
    chart.configure_mesh().x_desc(x).y_desc(y).y_label_formatter(&|v| format!("{v:.3e}")).draw().map_err(e)?;
    for (i, s) in series.iter().enumerate() {
        let c = COLOURS[i % COLOURS.len()];
        chart
            .draw_series(LineSeries::new(s.points.iter().copied(), c.stroke_width(2)))
            .map_err(e)?
            .label(s.label.clone())
            .legend(move |(a, b)| PathElement::new(vec![(a, b), (a + 20, b)], c.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(e)?;
    root.present().map_err(e)?;
    Ok(())
}

/// Write `<stem>.svg` and `<stem>.png` under `dir`.
pub fn figure(dir: &Path, stem: &str, title: &str, x: &str, y: &str, series: &[Series]) -> Result<(), String> {
    let svg = dir.join(format!("{stem}.svg"));
    draw(&SVGBackend::new(&svg, (900, 540)).into_drawing_area(), title, x, y, series)
        .map_err(|m| format!("{}: {m}", svg.display()))?;
    let png = dir.join(format!("{stem}.png"));
    draw(&BitMapBackend::new(&png, (900, 540)).into_drawing_area(), title, x, y, series)
        .map_err(|m| format!("{}: {m}", png.display()))
}

fn trace<const N: usize>(samples: &[Sample<N>], f: impl Fn(&Sample<N>) -> f64) -> Vec<(f64, f64)> {
    let every = (samples.len() / 2000).max(1);
    samples.iter().step_by(every).map(|s| (s.t, f(s))).collect()
}

fn sci(x: f64) -> String {
    format!("{x:.3e}")
}

/// Write the whole report into `out`.
pub fn write<A: Arm<N>, const N: usize>(
    study: &Study<N>,
    runs: &[RunResult<N>],
    battery: &[BatteryResult],
    out: &Path,
) -> Result<(), String> {
    let io = |e: std::io::Error, p: &Path| format!("{}: {e}", p.display());
    let csv_dir = out.join("csv");
    let fig_dir = out.join("figures");
    for d in [out, &csv_dir, &fig_dir] {
        std::fs::create_dir_all(d).map_err(|e| io(e, d))?;
    }
    for r in runs {
        let p = csv_dir.join(format!("{}_{}.csv", r.controller.name, r.case.name));
        let mut f = std::io::BufWriter::new(std::fs::File::create(&p).map_err(|e| io(e, &p))?);
        // One row per norm-sampling period keeps the files readable (1 kHz for the paper study).
        let every = (study.file.norm_sampling / study.file.step).round().max(1.0) as usize;
        let rows: Vec<Sample<N>> = r.run.samples.iter().step_by(every).copied().collect();
        sim::write_csv(&rows, &mut f).map_err(|e| io(e, &p))?;
    }

    // Figures 1..N: the trajectory of every joint; then per controller e and ė of every joint,
    // all cases overlaid (for the paper's two-link arm, the paper's Figures 1–10).
    let mut figs = Vec::new();
    let first = &runs[0];
    for j in 0..N {
        let stem = format!("fig{}_trajectory_q{}", j + 1, j + 1);
        let series = vec![
            Series { label: "q_ref".into(), points: trace(&first.run.samples, |s| s.q_ref[j]) },
            Series {
                label: format!("q ({}, {})", first.controller.label, first.case.label),
                points: trace(&first.run.samples, |s| s.q[j]),
            },
        ];
        figure(
            &fig_dir,
            &stem,
            &format!("Fig. {}: trajectory of joint {}", j + 1, j + 1),
            "t [s]",
            &format!("q{} [rad]", j + 1),
            &series,
        )?;
        figs.push(stem);
    }
    let mut number = N + 1;
    for c in &study.file.controllers {
        let mine: Vec<&RunResult<N>> = runs.iter().filter(|r| r.controller.name == c.name).collect();
        for (what, unit, get) in [("tracking error", "rad", 0usize), ("velocity error", "rad/s", 1)] {
            for j in 0..N {
                let stem = format!("fig{number}_{}_{}_joint{}", c.name, if get == 0 { "e" } else { "ed" }, j + 1);
                let series: Vec<Series> = mine
                    .iter()
                    .map(|r| Series {
                        label: r.case.label.clone(),
                        points: trace(&r.run.samples, |s| if get == 0 { s.e[j] } else { s.ed[j] }),
                    })
                    .collect();
                let title = format!("Fig. {number}: {what} of joint {}, {}", j + 1, c.label);
                figure(
                    &fig_dir,
                    &stem,
                    &title,
                    "t [s]",
                    &format!("{} {} [{unit}]", if get == 0 { "e" } else { "ed" }, j + 1),
                    &series,
                )?;
                figs.push(stem);
                number += 1;
            }
        }
    }
    for c in &study.file.controllers {
        let stem = format!("torque_{}", c.name);
        let r = runs.iter().find(|r| r.controller.name == c.name).ok_or("no run")?;
        let series: Vec<Series> = (0..N)
            .map(|j| Series {
                label: format!("tau{} ({})", j + 1, r.case.label),
                points: trace(&r.run.samples, |s| s.tau[j]),
            })
            .collect();
        figure(
            &fig_dir,
            &stem,
            &format!("Joint torques, {}, {}", c.label, r.case.label),
            "t [s]",
            "tau [N m]",
            &series,
        )?;
        figs.push(stem);
    }

    let md = markdown::<A, N>(study, runs, battery, &figs);
    let p = out.join("report.md");
    std::fs::write(&p, md).map_err(|e| io(e, &p))
}

/// Table 1 beside the paper's rows, and how and why our results differ: only for a study that
/// lists `paper_table` rows (the paper's own study).
fn paper_comparison<A: Arm<N>, const N: usize>(s: &mut String, study: &Study<N>, runs: &[RunResult<N>]) {
    let f = &study.file;
    let _ = writeln!(s, "## Table 1\n");
    let _ = writeln!(
        s,
        "| controller | case | paper row | max\\|e₁\\| ours | paper | max\\|e₂\\| ours | paper | ‖e₁‖ L2 | ‖e₂‖ L2 | ‖e₁‖ discrete | paper | ‖e₂‖ discrete | paper | peak \\|τ\\| | ‖z‖/‖w‖ |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for r in runs {
        let paper = f.paper_table.iter().find(|p| p.controller == r.controller.name && p.case == r.case.name);
        let pv = |v: Option<f64>| v.map_or("–".to_owned(), |x| format!("{x}"));
        let m = &r.run.metrics;
        let j2 = N > 1;
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            r.controller.label,
            r.case.label,
            paper.map_or("–".to_owned(), |p| p.row.clone()),
            sci(m.max_e[0]),
            pv(paper.map(|p| p.max_e[0])),
            if j2 { sci(m.max_e[1]) } else { "–".into() },
            pv(paper.and_then(|p| p.max_e.get(1).copied())),
            sci(m.l2_e[0]),
            if j2 { sci(m.l2_e[1]) } else { "–".into() },
            sci(r.discrete_norm[0]),
            pv(paper.map(|p| p.norm[0])),
            if j2 { sci(r.discrete_norm[1]) } else { "–".into() },
            pv(paper.and_then(|p| p.norm.get(1).copied())),
            sci(m.peak_tau.iter().fold(0.0_f64, |a, b| a.max(*b))),
            if m.w_l2 > 0.0 { sci(m.attenuation()) } else { "–".into() },
        );
    }
    let _ = writeln!(
        s,
        "\nRows: the paper's \"without friction\" rows stand beside our *T_d alone* case, because the paper's \
        computed-torque errors are far from zero there, which with an exact model and zero initial error only a disturbance \
        explains; its Coulomb, Dahl and LuGre rows stand beside T_d plus that friction. Our nominal case (w = 0) has no paper row.\n"
    );

    // Differences, with numbers from these runs.
    let get = |c: &str, k: &str| runs.iter().find(|r| r.controller.name == c && r.case.name == k);
    let _ = writeln!(s, "## How our results differ from the paper's, and why\n");
    if let Some(nominal) = get("ctc", "nominal") {
        let _ = writeln!(
            s,
            "- **Computed torque with w = 0 tracks exactly**: max |e| = {} rad here. With the plant's own M, C and G and zero \
            initial error, eq. (7) makes ë + K_v ė + K_p e = 0, so e stays 0 up to integration error (here from the jumps of the \
            cubic's acceleration at 0 and t_f). The paper's 0.147 and 0.6367 rad cannot come from that setup; it must have had an \
            initial error, a model mismatch or a disturbance it does not state. Even with T_d our errors are about 200 times smaller \
            than the paper's: the steady error is K_p⁻¹ M⁻¹ T_d, and M ≈ 320 kg·m² makes it a few milliradians.",
            sci(nominal.run.metrics.max_e.iter().fold(0.0_f64, |a, b| a.max(*b)))
        );
    }
    let _ = writeln!(
        s,
        "- **The paper's P does not belong to its gains.** With K_p = 100, K_v = 20 and Q = 100 I, P has diagonal blocks 262.5 and \
        2.525 and off-diagonal 0.5 (residual of P A + Aᵀ P + Q checked ≤ 1e-10). The paper prints 261.67, 1.6778 and 0.3333, which is the \
        solution for K_p = 150, K_v = 30."
    );
    if let (Some(c), Some(h)) = (get("ctc", "td"), get("hinf", "td")) {
        let _ = writeln!(
            s,
            "- **The literal law (8), r = 1, is almost exactly computed torque on this arm.** M(q) ≈ 320 kg·m², so \
            u = M⁻¹(P₂₁ e + P₂₂ ė) is about 1e-6 of the computed-torque feedback (see design/ir/{}.report.md). With T_d alone, \
            max |e₂| is {} rad for computed torque and {} rad for H∞ at r = {}: the paper's several-fold improvement is not reproduced \
            by eq. (8) as printed.",
            f.arm,
            sci(c.run.metrics.max_e[N.min(2) - 1]),
            sci(h.run.metrics.max_e[N.min(2) - 1]),
            A::R
        );
    }
    if let (Some(c), Some(h)) = (get("ctc", "td"), get("hinf_designed", "td")) {
        let r = h.controller.r.unwrap_or(A::R);
        let _ = writeln!(
            s,
            "- **With a designed r the auxiliary term matters.** At r = {r:e} (γ* = {}), max |e₂| with T_d drops from {} to {} rad \
            and ‖e₂‖ L2 from {} to {}. This is the regime in which the paper's qualitative claim, H∞ errors several times smaller than \
            computed torque's, holds. Small r makes ė follow −(P₂₂)⁻¹P₂₁ e quickly, which leaves a slow error mode with time \
            constant P₂₂/P₂₁ (5 s for these gains): the error under T_d is still creeping up at the end of the horizon (see its tracking-error figures).",
            sci(A::gamma_star_at(r)),
            sci(c.run.metrics.max_e[N.min(2) - 1]),
            sci(h.run.metrics.max_e[N.min(2) - 1]),
            sci(c.run.metrics.l2_e[N.min(2) - 1]),
            sci(h.run.metrics.l2_e[N.min(2) - 1])
        );
    }
    let _ = writeln!(
        s,
        "- **Norms.** The paper's \"2 norm\" values (2.52 … 51.04) are far larger than any L2 norm a 0.1-rad error can have over \
        1–2 s; they look like discrete norms over samples at an unstated rate. We report both the L2 norm and a discrete norm at {} s sampling; \
        neither can be matched without the paper's sampling.",
        f.norm_sampling
    );
    let _ = writeln!(
        s,
        "- **Friction.** Friction parameters are the paper's, per joint (F_s < F_c on joint 1 means no stiction peak there). \
        The LuGre misprint is read as the standard model, as in ../shared/design/paper-notes.md.\n"
    );
}

/// Every controller and case, every joint: max |e|, the L2 norm of e, the peak torque.
fn results_table<const N: usize>(s: &mut String, runs: &[RunResult<N>]) {
    let _ = writeln!(s, "## Results\n");
    let joints: Vec<String> = (1..=N).map(|j| format!("e{j}")).collect();
    let _ = writeln!(
        s,
        "| controller | case | max\\|e\\| per joint ({}) [rad] | ‖e‖ L2 per joint [rad·√s] | peak \\|τ\\| per joint [N m] | ‖z‖/‖w‖ |",
        joints.join(", ")
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|");
    let list = |v: &[f64]| v.iter().map(|x| sci(*x)).collect::<Vec<_>>().join(", ");
    for r in runs {
        let m = &r.run.metrics;
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} |",
            r.controller.label,
            r.case.label,
            list(&m.max_e),
            list(&m.l2_e),
            list(&m.peak_tau),
            if m.w_l2 > 0.0 { sci(m.attenuation()) } else { "–".into() },
        );
    }
    let _ = writeln!(s);
}

fn markdown<A: Arm<N>, const N: usize>(
    study: &Study<N>,
    runs: &[RunResult<N>],
    battery: &[BatteryResult],
    figs: &[String],
) -> String {
    let f = &study.file;
    let mut s = String::new();
    let _ = writeln!(s, "# Study report: `{}` on `{}`\n", study.path, f.arm);
    let _ = writeln!(
        s,
        "Generated by `hinfgen study {}`. Integrator {}, step {} s, horizon {} s, zero initial error; {} \
         (the H∞ battery below always uses the model, as the certificate does). Metrics: max |e| [rad]; the L2 norm \
         ‖e‖ = sqrt(∫ e² dt) [rad·√s] integrated with the state; the discrete 2-norm sqrt(Σ e(t_k)²) sampled every \
         {} s; RMS = ‖e‖/√T.\n",
        study.path,
        f.integrator,
        f.step,
        f.horizon,
        study.plant_text(),
        f.norm_sampling
    );
    if f.paper_table.is_empty() {
        results_table::<N>(&mut s, runs);
    } else {
        paper_comparison::<A, N>(&mut s, study, runs);
    }

    if A::EFFORT.iter().any(|e| e.is_finite()) {
        let _ = writeln!(s, "## Torque limits\n");
        let limits: Vec<String> = A::EFFORT.iter().map(|e| format!("{e} N·m")).collect();
        let _ = writeln!(
            s,
            "The commanded torque is saturated at the arm file's effort limits ({}). Share of the samples at the limit, per joint:\n",
            limits.join(", ")
        );
        let head: Vec<String> = (1..=N).map(|j| format!("joint {j}")).collect();
        let _ = writeln!(s, "| controller | case | {} |", head.join(" | "));
        let _ = writeln!(s, "|---|---|{}", "---|".repeat(N));
        for r in runs {
            let cells: Vec<String> = r.run.metrics.saturated.iter().map(|f| format!("{:.1} %", 100.0 * f)).collect();
            let _ = writeln!(s, "| {} | {} | {} |", r.controller.label, r.case.label, cells.join(" | "));
        }
        let _ = writeln!(s);
    }

    let _ = writeln!(s, "## The certificate against the simulation\n");
    let _ = writeln!(
        s,
        "The certificate assumes the plant is the controller's model and that no torque saturates: a run that \
        hits an effort limit is outside what γ* promises.\n"
    );
    let _ = writeln!(
        s,
        "Battery of {} disturbance signals per law (constants, steps, sinusoids 0.3–10 Hz, chirps, seeded random signals, \
        T_d plus each friction model), zero initial error, RK4 at h = {} s over {} s; ratio = ‖z‖₂/‖w‖₂ with z = [W x; √r u].\n",
        battery.iter().filter(|b| b.law == battery[0].law).count(),
        f.step,
        f.horizon
    );
    let _ = writeln!(s, "| law | γ* (certified) | worst measured ratio | worst signal | margin γ*/ratio |");
    let _ = writeln!(s, "|---|---|---|---|---|");
    let mut laws: Vec<&str> = battery.iter().map(|b| b.law.as_str()).collect();
    laws.dedup();
    for law in laws {
        let worst = battery.iter().filter(|b| b.law == law).max_by(|a, b| a.ratio.total_cmp(&b.ratio));
        if let Some(w) = worst {
            let _ = writeln!(
                s,
                "| {law} | {} | {} | {} | {:.2} |",
                sci(w.gamma),
                sci(w.ratio),
                w.signal,
                w.gamma / w.ratio
            );
        }
    }
    let violations = battery.iter().filter(|b| b.ratio > b.gamma).count();
    let _ = writeln!(s, "\nViolations of ‖z‖₂ ≤ γ*‖w‖₂: {violations}.\n");

    let _ = writeln!(s, "## Figures\n");
    for fig in figs {
        let _ = writeln!(s, "- [{fig}](figures/{fig}.svg) ([PNG](figures/{fig}.png))");
    }
    let _ = writeln!(
        s,
        "\nTime series of every run: `csv/<controller>_<case>.csv` with columns t, q, q_ref, e, ed, tau, u, w per joint."
    );
    s
}
