//! The study report: report.md, rendered by askama from `templates/report.md` over the typed
//! [`ReportView`], the figures (SVG and PNG, via plotters) and the CSV time series of every run.
//!
//! Every number in the report is computed from the runs, the battery and the arm's generated
//! functions ([`crate::analysis`]); nothing in this module is particular to one arm or paper.
//! Commentary particular to a study lives in the notes file its study file names
//! (`notes = "paper.notes.md"`, relative to the study file), which the report includes as its
//! "Notes" section.
//!
//! # Placeholders in notes
//!
//! A notes file is markdown. `{{key}}` is replaced by a computed value, `{{a / b}}` by the ratio
//! of two; an unknown key, or an unclosed `{{`, is an error naming the notes file, the line and
//! the key, and nothing is written. A key the study defines but this run did not compute (the
//! battery's under `--no-battery`) prints as "–". Values print with 4 significant digits (plain decimals from
//! 0.01 to 1e5, scientific otherwise). Keys (joints `j` count from 1):
//!
//! - `<controller>.<case>.max_e<j>`, `.l2_e<j>`, `.norm<j>` (discrete norm), `.e_end<j>` (|e| at
//!   the horizon), `.peak_tau<j>`, `.peak_u<j>`, `.ratio` (‖z‖/‖w‖, runs with w ≠ 0),
//!   `.aux_ratio` (‖u‖/‖M(K_p e + K_v ė)‖, H∞ runs), `.peak_friction<j>` (friction cases);
//! - `<controller>.steady_e<j>` (equilibrium error at q_f under T_d), `.slowest_pole`,
//!   `.slowest_time` (−1/Re of the slowest pole [s]), `.fastest_pole`, `.r` (H∞ controllers);
//! - `certificate.<k>.gamma`, `.worst_ratio`, `.margin`, `.u_share_pct`, `.frozen_gain`,
//!   `.tightness` for the k-th law of the battery table (0: computed torque, then each
//!   `battery.r` in order);
//! - `mass.eig_min`, `mass.eig_max` (eigenvalues of M(q) along the reference);
//! - `friction.fc<j>`, `friction.sigma0<j>`, `friction.fc_over_sigma0<j>`, `stroke<j>`
//!   (max − min of q_ref [rad]);
//! - `study.horizon`, `study.step`, `study.norm_sampling`;
//! - with an `[uncertainty]` sweep, per swept controller and case:
//!   `sweep.<controller>.<case>.max_e<j>.<p>` and `.l2_e<j>.<p>` with `<p>` one of p50, p90, p95,
//!   p99, max (the robustness section's percentiles), `.failed_pct`, `.saturated_pct`.
//!
//! # Extension point
//!
//! [`write_with`] takes extra [`Section`]s (a title, markdown and [`Figure`]s that the report
//! draws), rendered after the certificate section; [`write`] is `write_with` with none.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use askama::Template;
use plotters::prelude::*;

use crate::analysis;
use crate::arm::Arm;
use crate::sim::{self, Integrator, Law, Sample, Scenario};
use crate::study::{BatteryResult, FrictionModel, RunResult, Study};

/// A labelled line.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend entry; series with the same label share a colour across a figure's panels.
    pub label: String,
    /// (x, y) points in plot order.
    pub points: Vec<(f64, f64)>,
}

impl Series {
    /// A line from its label and points.
    #[must_use]
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series { label: label.into(), points }
    }
}

/// One plot of a [`Figure`].
pub struct Panel {
    /// Title above the plot.
    pub title: String,
    /// x-axis label.
    pub x: String,
    /// y-axis label.
    pub y: String,
    /// The lines.
    pub series: Vec<Series>,
    /// References (q_ref), drawn dashed, thicker and on top of `series`, so that a curve that
    /// tracks them does not hide them.
    pub references: Vec<Series>,
}

/// A figure: panels on a grid, one legend for all of them beside the grid.
pub struct Figure {
    /// File stem under figures/.
    pub stem: String,
    /// Caption, also the figure's entry in the report's list.
    pub title: String,
    /// Panels per row.
    pub columns: usize,
    /// The panels, row by row.
    pub panels: Vec<Panel>,
}

/// An extra report section (the extension point of [`write_with`]): for example the Monte Carlo
/// robustness section, with its percentile tables per controller and joint, its figure and the
/// worst sample.
pub struct Section {
    /// Heading.
    pub title: String,
    /// Body, markdown, before the tables.
    pub markdown: String,
    /// Tables after the body, rendered like the report's own.
    pub tables: Vec<Table>,
    /// Figures the report draws into figures/ and lists with the others.
    pub figures: Vec<Figure>,
    /// Values the section adds to the notes' placeholders (`sweep.…` of the robustness section).
    pub values: Vec<(String, f64)>,
}

const COLOURS: [RGBColor; 8] = [
    RGBColor(0, 0, 0),
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(140, 86, 75),
    RGBColor(23, 190, 207),
];

/// Width of the legend column [px].
const LEGEND_WIDTH: u32 = 300;
/// Size of one panel [px].
const PANEL: (u32, u32) = (640, 300);

/// A tick label for `v` on an axis spanning [lo, hi]: plain decimals with as many digits as the
/// tick spacing needs when the axis's magnitude is ordinary (1e-3 to 1e5), clean scientific
/// notation otherwise, and "0" for values that are round-off next to the span.
#[must_use]
pub fn tick_label(v: f64, lo: f64, hi: f64) -> String {
    let span = (hi - lo).abs();
    let mag = lo.abs().max(hi.abs());
    if mag == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    if v.abs() <= 1e-9 * span.max(f64::MIN_POSITIVE) {
        return "0".to_owned();
    }
    // Plotters puts about ten ticks on an axis; one more digit than their spacing needs
    // covers its 2-, 2.5- and 5-steps.
    let spacing = if span > 0.0 { span / 10.0 } else { mag };
    let digits = |scale: f64| ((-(spacing / scale).log10()).ceil() + 1.0).clamp(0.0, 15.0) as usize;
    if (1e-3..1e5).contains(&mag) {
        trim(format!("{v:.*}", digits(1.0)))
    } else {
        let exponent = mag.log10().floor() as i32;
        let scale = 10f64.powi(exponent);
        format!("{}e{exponent}", trim(format!("{:.*}", digits(scale).min(6), v / scale)))
    }
}

/// "1.500" → "1.5", "2.000" → "2"; "-0" → "0".
fn trim(s: String) -> String {
    let s = if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_owned() } else { s };
    if s == "-0" { "0".to_owned() } else { s }
}

/// A value in the report's text and tables: 4 significant digits, plain decimals from 0.01 to
/// 1e5, scientific otherwise.
#[must_use]
pub fn num(x: f64) -> String {
    if x == 0.0 {
        return "0".to_owned();
    }
    if !x.is_finite() {
        return format!("{x}");
    }
    let a = x.abs();
    if (0.01..1e5).contains(&a) {
        let decimals = (3 - a.log10().floor() as i32).max(0) as usize;
        trim(format!("{x:.decimals$}"))
    } else {
        let text = format!("{x:.3e}");
        let (mantissa, exponent) = text.split_once('e').unwrap_or((&text, "0"));
        format!("{}e{exponent}", trim(mantissa.to_owned()))
    }
}

fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, plotters::coord::Shift>, fig: &Figure) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |err: DrawingAreaErrorKind<DB::ErrorType>| err.to_string();
    root.fill(&WHITE).map_err(e)?;
    let root = root.titled(&fig.title, ("sans-serif", 22)).map_err(e)?;
    let (width, _) = root.dim_in_pixel();
    let (grid, legend) = root.split_horizontally(width.saturating_sub(LEGEND_WIDTH));
    // One colour per label over the whole figure, in order of first appearance.
    let mut labels: Vec<(&str, bool)> = Vec::new();
    for p in &fig.panels {
        // References first: they take the first colour, black.
        let lines = p.references.iter().map(|s| (s, true)).chain(p.series.iter().map(|s| (s, false)));
        for (s, dashed) in lines {
            if !labels.iter().any(|(l, _)| *l == s.label) {
                labels.push((&s.label, dashed));
            }
        }
    }
    let colour = |label: &str| COLOURS[labels.iter().position(|(l, _)| *l == label).unwrap_or(0) % COLOURS.len()];
    let columns = fig.columns.max(1);
    let rows = fig.panels.len().div_ceil(columns);
    let areas = grid.split_evenly((rows, columns));
    for (area, panel) in areas.iter().zip(&fig.panels) {
        let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
        for s in panel.series.iter().chain(&panel.references) {
            for &(a, b) in &s.points {
                x0 = x0.min(a);
                x1 = x1.max(a);
                y0 = y0.min(b);
                y1 = y1.max(b);
            }
        }
        if !(x0.is_finite() && x1.is_finite()) {
            (x0, x1) = (0.0, 1.0);
        }
        if !(y0.is_finite() && y1.is_finite()) {
            (y0, y1) = (0.0, 0.0);
        }
        if x1 <= x0 {
            x1 = x0 + 1.0;
        }
        // A flat line (u = 0 under computed torque) gets a unit-sized band around it.
        let pad = if y1 > y0 { 0.05 * (y1 - y0) } else { y0.abs().max(1.0) * 0.5 };
        let (ylo, yhi) = (y0 - pad, y1 + pad);
        let mut chart = ChartBuilder::on(area)
            .caption(&panel.title, ("sans-serif", 16))
            .margin(8)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, ylo..yhi)
            .map_err(e)?;
        chart
            .configure_mesh()
            .x_desc(panel.x.as_str())
            .y_desc(panel.y.as_str())
            .x_labels(8)
            .y_labels(8)
            .x_label_formatter(&|v| tick_label(*v, x0, x1))
            .y_label_formatter(&|v| tick_label(*v, ylo, yhi))
            .draw()
            .map_err(e)?;
        for s in &panel.series {
            let c = colour(&s.label);
            chart.draw_series(LineSeries::new(s.points.iter().copied(), c.stroke_width(2))).map_err(e)?;
        }
        // The dashed references last, so that the measured curves do not hide them.
        for s in &panel.references {
            let c = colour(&s.label);
            chart.draw_series(DashedLineSeries::new(s.points.iter().copied(), 10, 6, c.stroke_width(3))).map_err(e)?;
        }
    }
    // The legend, beside the panels so that it covers no curve.
    for (k, (label, dashed)) in labels.iter().enumerate() {
        let y = 40 + 24 * k as i32;
        let c = colour(label);
        let style = c.stroke_width(if *dashed { 3 } else { 2 });
        if *dashed {
            legend.draw(&PathElement::new(vec![(10, y), (20, y)], style)).map_err(e)?;
            legend.draw(&PathElement::new(vec![(26, y), (36, y)], style)).map_err(e)?;
        } else {
            legend.draw(&PathElement::new(vec![(10, y), (36, y)], style)).map_err(e)?;
        }
        legend.draw(&Text::new((*label).to_owned(), (44, y - 8), ("sans-serif", 15))).map_err(e)?;
    }
    root.present().map_err(e)?;
    Ok(())
}

fn figure_size(fig: &Figure) -> (u32, u32) {
    let columns = fig.columns.max(1) as u32;
    let rows = fig.panels.len().div_ceil(fig.columns.max(1)) as u32;
    (PANEL.0 * columns + LEGEND_WIDTH, PANEL.1 * rows.max(1) + 40)
}

/// Write `<stem>.svg` and `<stem>.png` under `dir`.
pub fn draw_figure(dir: &Path, fig: &Figure) -> Result<(), String> {
    let size = figure_size(fig);
    let svg = dir.join(format!("{}.svg", fig.stem));
    draw(&SVGBackend::new(&svg, size).into_drawing_area(), fig).map_err(|m| format!("{}: {m}", svg.display()))?;
    let png = dir.join(format!("{}.png", fig.stem));
    draw(&BitMapBackend::new(&png, size).into_drawing_area(), fig).map_err(|m| format!("{}: {m}", png.display()))
}

/// At most about 2000 points of a run.
fn trace<const N: usize>(samples: &[Sample<N>], f: impl Fn(&Sample<N>) -> (f64, f64)) -> Vec<(f64, f64)> {
    let every = (samples.len() / 2000).max(1);
    samples.iter().step_by(every).map(f).collect()
}

/// A markdown table: header cells and rows of cells, already formatted.
pub struct Table {
    /// Header cells.
    pub head: Vec<String>,
    /// Rows of cells, each as long as `head`.
    pub rows: Vec<Vec<String>>,
}

/// The notes section: the notes file's path and its text with the placeholders resolved.
pub struct Notes {
    /// The notes file as the report names it.
    pub path: String,
    /// Markdown.
    pub text: String,
}

/// A figure's entry in the report's list.
pub struct FigureLink {
    /// File stem under figures/.
    pub stem: String,
    /// Caption.
    pub title: String,
}

/// Everything report.md shows, computed and formatted: the template only loops and inserts.
#[derive(Template)]
#[template(path = "report.md", escape = "none")]
pub struct ReportView {
    /// The study file.
    pub study: String,
    /// The arm.
    pub arm: String,
    /// The setup paragraph.
    pub setup: String,
    /// What the results tables show.
    pub results_intro: String,
    /// Errors per joint, attenuation and the auxiliary ratio of every run.
    pub results: Table,
    /// Peak torques and auxiliary inputs per joint of every run.
    pub torques: Table,
    /// How the paper's rows map onto ours.
    pub paper_intro: String,
    /// Ours beside the paper's, every joint (studies with `paper_table` rows).
    pub paper: Option<Table>,
    /// How the steady state and poles are computed.
    pub steady_intro: String,
    /// Per controller: the steady error, the horizon's error, the poles.
    pub steady: Table,
    /// The range of M(q)'s eigenvalues along the reference.
    pub mass_scale: String,
    /// What the friction tables show.
    pub friction_intro: String,
    /// Per joint: F_c, σ₀, F_c/σ₀, the stroke.
    pub friction_parameters: Table,
    /// Per friction run: peak friction torque per joint against F_c.
    pub friction: Option<Table>,
    /// The effort limits.
    pub saturation_intro: String,
    /// Share of samples at the limit, per joint (arms with effort limits).
    pub saturation: Option<Table>,
    /// The battery and what the certificate assumes.
    pub certificate_intro: String,
    /// Per law: γ*, the worst ratio, the √r u share, the frozen-configuration gain.
    pub certificate: Option<Table>,
    /// Violations and the meaning of the columns.
    pub certificate_outro: String,
    /// Extra sections ([`write_with`]).
    pub sections: Vec<SectionView>,
    /// The study's notes, if it names a notes file.
    pub notes: Option<Notes>,
    /// Every figure.
    pub figures: Vec<FigureLink>,
}

/// An extra section as the template shows it.
pub struct SectionView {
    /// Heading.
    pub title: String,
    /// Body, markdown.
    pub markdown: String,
    /// Tables after the body.
    pub tables: Vec<Table>,
}

/// Write the whole report into `out`.
pub fn write<A: Arm<N>, const N: usize>(
    study: &Study<N>,
    runs: &[RunResult<N>],
    battery: &[BatteryResult],
    out: &Path,
) -> Result<(), String> {
    write_with::<A, N>(study, runs, battery, Vec::new(), out)
}

/// [`write`] with extra sections after the certificate (the Monte Carlo robustness section, for
/// example): their markdown goes into report.md and their figures into figures/. Everything is
/// computed and rendered before the first file is written, so a bad notes file writes nothing.
pub fn write_with<A: Arm<N>, const N: usize>(
    study: &Study<N>,
    runs: &[RunResult<N>],
    battery: &[BatteryResult],
    sections: Vec<Section>,
    out: &Path,
) -> Result<(), String> {
    if runs.is_empty() {
        return Err(format!("{}: no runs to report", study.path));
    }
    let mut figures = figures::<A, N>(study, runs);
    let extra: Vec<(String, f64)> = sections.iter().flat_map(|s| s.values.iter().cloned()).collect();
    let mut view = view::<A, N>(study, runs, battery, &extra)?;
    for s in sections {
        view.sections.push(SectionView { title: s.title, markdown: s.markdown, tables: s.tables });
        figures.extend(s.figures);
    }
    view.figures = figures.iter().map(|f| FigureLink { stem: f.stem.clone(), title: f.title.clone() }).collect();
    let rendered = view.render().map_err(|e| format!("report template: {e}"))?;
    // Sections the study leaves out leave their blank lines behind: one blank line between blocks.
    let mut md = String::with_capacity(rendered.len());
    let mut blank = false;
    for line in rendered.lines() {
        let empty = line.trim().is_empty();
        if !(empty && blank) {
            md.push_str(line);
            md.push('\n');
        }
        blank = empty;
    }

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
    for f in &figures {
        draw_figure(&fig_dir, f)?;
    }
    let p = out.join("report.md");
    std::fs::write(&p, md).map_err(|e| io(e, &p))
}

/// The figures of the runs: per joint the trajectory; per controller and joint e and ė with every
/// case overlaid; per controller τ and u of every joint and case; per friction case the friction
/// torque against time and against velocity.
fn figures<A: Arm<N>, const N: usize>(study: &Study<N>, runs: &[RunResult<N>]) -> Vec<Figure> {
    let mut figs = Vec::new();
    // The trajectory under the first case with a disturbance, where the controllers differ.
    let shown = study
        .file
        .cases
        .iter()
        .filter(|c| runs.iter().any(|r| r.case.name == c.name))
        .find(|c| c.td || c.friction != FrictionModel::None)
        .unwrap_or(&runs[0].case);
    let shown_runs: Vec<&RunResult<N>> = runs.iter().filter(|r| r.case.name == shown.name).collect();
    for j in 0..N {
        let reference = Series::line("q_ref", trace(&shown_runs[0].run.samples, |s| (s.t, s.q_ref[j])));
        let series = shown_runs
            .iter()
            .map(|r| Series::line(r.controller.label.clone(), trace(&r.run.samples, |s| (s.t, s.q[j]))))
            .collect();
        let error = shown_runs
            .iter()
            .map(|r| Series::line(r.controller.label.clone(), trace(&r.run.samples, |s| (s.t, s.e[j]))))
            .collect();
        figs.push(Figure {
            stem: format!("fig{}_trajectory_q{}", j + 1, j + 1),
            title: format!("Fig. {}: trajectory of joint {}, {}", j + 1, j + 1, shown.label),
            columns: 1,
            panels: vec![
                Panel {
                    title: format!("q{} (solid, per controller) and q_ref (dashed)", j + 1),
                    x: "t [s]".into(),
                    y: format!("q{} [rad]", j + 1),
                    series,
                    references: vec![reference],
                },
                Panel {
                    title: format!("e{} = q_ref − q", j + 1),
                    x: "t [s]".into(),
                    y: format!("e{} [rad]", j + 1),
                    series: error,
                    references: Vec::new(),
                },
            ],
        });
    }
    let mut number = N + 1;
    for c in &study.file.controllers {
        let mine: Vec<&RunResult<N>> = runs.iter().filter(|r| r.controller.name == c.name).collect();
        for (what, short, unit) in [("tracking error", "e", "rad"), ("velocity error", "ed", "rad/s")] {
            for j in 0..N {
                let series = mine
                    .iter()
                    .map(|r| {
                        Series::line(
                            r.case.label.clone(),
                            trace(&r.run.samples, |s| (s.t, if short == "e" { s.e[j] } else { s.ed[j] })),
                        )
                    })
                    .collect();
                figs.push(Figure {
                    stem: format!("fig{number}_{}_{short}_joint{}", c.name, j + 1),
                    title: format!("Fig. {number}: {what} of joint {}, {}", j + 1, c.label),
                    columns: 1,
                    panels: vec![Panel {
                        title: format!("{short}{}", j + 1),
                        x: "t [s]".into(),
                        y: format!("{short}{} [{unit}]", j + 1),
                        series,
                        references: Vec::new(),
                    }],
                });
                number += 1;
            }
        }
    }
    for c in &study.file.controllers {
        let mine: Vec<&RunResult<N>> = runs.iter().filter(|r| r.controller.name == c.name).collect();
        let hinf = matches!(study.law::<A>(c), Law::Hinf { .. });
        let mut panels = Vec::new();
        for j in 0..N {
            let per_case = |get: &dyn Fn(&Sample<N>) -> f64| -> Vec<Series> {
                mine.iter()
                    .map(|r| Series::line(r.case.label.clone(), trace(&r.run.samples, |s| (s.t, get(s)))))
                    .collect()
            };
            panels.push(Panel {
                title: format!("τ{} (applied torque)", j + 1),
                x: "t [s]".into(),
                y: format!("τ{} [N m]", j + 1),
                series: per_case(&|s| s.tau[j]),
                references: Vec::new(),
            });
            if hinf {
                panels.push(Panel {
                    title: format!("u{} (auxiliary input)", j + 1),
                    x: "t [s]".into(),
                    y: format!("u{} [N m]", j + 1),
                    series: per_case(&|s| s.u[j]),
                    references: Vec::new(),
                });
            }
        }
        figs.push(Figure {
            stem: format!("torque_{}", c.name),
            title: if hinf {
                format!("Joint torques τ and auxiliary inputs u, {}, every case", c.label)
            } else {
                format!("Joint torques τ, {}, every case (u = 0)", c.label)
            },
            columns: if hinf { 2 } else { 1 },
            panels,
        });
    }
    for case in study.file.cases.iter().filter(|c| c.friction != FrictionModel::None) {
        let mine: Vec<&RunResult<N>> = runs.iter().filter(|r| r.case.name == case.name).collect();
        let mut panels = Vec::new();
        for j in 0..N {
            let per_controller = |get: &dyn Fn(&Sample<N>) -> (f64, f64)| -> Vec<Series> {
                mine.iter().map(|r| Series::line(r.controller.label.clone(), trace(&r.run.samples, get))).collect()
            };
            panels.push(Panel {
                title: format!("friction torque of joint {} against time", j + 1),
                x: "t [s]".into(),
                y: format!("F{} [N m]", j + 1),
                series: per_controller(&|s| (s.t, s.friction[j])),
                references: Vec::new(),
            });
            panels.push(Panel {
                title: format!("friction torque of joint {} against velocity", j + 1),
                x: format!("qd{} [rad/s]", j + 1),
                y: format!("F{} [N m]", j + 1),
                series: per_controller(&|s| (s.qd[j], s.friction[j])),
                references: Vec::new(),
            });
        }
        figs.push(Figure {
            stem: format!("friction_{}", case.name),
            title: format!("Friction torque, {} ({} model), every controller", case.label, case.friction.name()),
            columns: 2,
            panels,
        });
    }
    figs
}

/// "(a, b, c)" with [`num`].
fn tuple(v: &[f64]) -> String {
    format!("({})", v.iter().map(|x| num(*x)).collect::<Vec<_>>().join(", "))
}

fn joint_heads(what: &str, n: usize) -> Vec<String> {
    (1..=n).map(|j| format!("{what}{j}")).collect()
}

/// A computed value for the notes' placeholders.
fn put(values: &mut BTreeMap<String, Option<f64>>, key: String, value: f64) {
    values.insert(key, Some(value));
}

/// The law label the battery ([`crate::study::run_battery`]) gives each law, and the law.
fn battery_laws<const N: usize>(study: &Study<N>) -> Vec<(String, Law)> {
    let mut laws = vec![("computed torque".to_owned(), Law::ComputedTorque)];
    if let Some(b) = &study.file.battery {
        laws.extend(b.r.iter().map(|&r| (format!("H∞, r = {r:e}"), Law::Hinf { r })));
    }
    laws
}

/// β*'s maximising configuration of arm `A`, from its generated module.
fn beta_star_at<const N: usize>(name: &str) -> Option<[f64; N]> {
    macro_rules! lookup {
        ($module:ident, $ty:ident, $n:literal) => {
            if name == stringify!($module) {
                let at: &[f64] = &hinfgen_generated::$module::BETA_STAR_AT;
                return (at.len() == N).then(|| core::array::from_fn(|i| at[i]));
            }
        };
    }
    hinfgen_generated::for_each_arm!(lookup);
    None
}

/// The path of the study's notes file, relative to the study file.
#[must_use]
pub fn notes_path<const N: usize>(study: &Study<N>) -> Option<PathBuf> {
    let notes = study.file.notes.as_ref()?;
    Some(Path::new(&study.path).parent().unwrap_or(Path::new("")).join(notes))
}

/// Replace the `{{key}}` and `{{a / b}}` placeholders of a notes file (see the module docs).
///
/// `values` holds every key the study defines; `None` for a value this run did not compute (the
/// battery's under `--no-battery`, a steady state Newton's method did not find), which prints as
/// "–", so that the same notes serve every run of their study.
pub fn resolve_notes(text: &str, values: &BTreeMap<String, Option<f64>>, path: &str) -> Result<String, String> {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    let line_of = |rest: &str| text[..text.len() - rest.len()].matches('\n').count() + 1;
    while let Some(start) = rest.find("{{") {
        out.push_str(&rest[..start]);
        let after = &rest[start + 2..];
        let Some(end) = after.find("}}") else {
            return Err(format!("{path}: line {}: `{{{{` without a closing `}}}}`", line_of(&rest[start..])));
        };
        let inner = after[..end].trim();
        let lookup = |key: &str| {
            values.get(key.trim()).copied().ok_or_else(|| {
                format!(
                    "{path}: line {}: unknown placeholder `{}` in `{{{{{inner}}}}}` (keys are listed in the docs of src/report.rs)",
                    line_of(&rest[start..]),
                    key.trim()
                )
            })
        };
        let value = match inner.split_once('/') {
            Some((a, b)) => {
                let (a, b) = (lookup(a)?, lookup(b)?);
                a.zip(b).map(|(a, b)| a / b)
            }
            None => lookup(inner)?,
        };
        out.push_str(&value.map_or("–".to_owned(), num));
        rest = &after[end + 2..];
    }
    out.push_str(rest);
    Ok(out)
}

/// Compute every table and value of the report.
#[allow(clippy::too_many_lines)]
fn view<A: Arm<N>, const N: usize>(
    study: &Study<N>,
    runs: &[RunResult<N>],
    battery: &[BatteryResult],
    extra: &[(String, f64)],
) -> Result<ReportView, String> {
    let f = &study.file;
    let mut values = BTreeMap::new();
    for (k, v) in extra {
        put(&mut values, k.clone(), *v);
    }
    put(&mut values, "study.horizon".into(), f.horizon);
    put(&mut values, "study.step".into(), f.step);
    put(&mut values, "study.norm_sampling".into(), f.norm_sampling);
    // The simulated plant's parameters and friction, as the study's runs use them.
    let (plant, fr) = study.simulated::<A>().map_err(|e| e.to_string())?;

    // Results: every run, every joint.
    let mut head = vec!["controller".to_owned(), "case".to_owned()];
    head.extend((1..=N).map(|j| format!("max\\|e{j}\\| [rad]")));
    head.extend(joint_heads("‖e", N).into_iter().map(|h| h + "‖ L2 [rad·√s]"));
    head.push("‖z‖/‖w‖".into());
    head.push("‖u‖/‖M(K_p e + K_v ė)‖".into());
    let mut results = Table { head, rows: Vec::new() };
    let mut head = vec!["controller".to_owned(), "case".to_owned()];
    head.extend(joint_heads("peak \\|τ", N).into_iter().map(|h| h + "\\| [N m]"));
    head.extend(joint_heads("peak \\|u", N).into_iter().map(|h| h + "\\| [N m]"));
    let mut torques = Table { head, rows: Vec::new() };
    for r in runs {
        let m = &r.run.metrics;
        let key = format!("{}.{}", r.controller.name, r.case.name);
        let last = r.run.samples.last().ok_or("a run without samples")?;
        let peak_u: [f64; N] = core::array::from_fn(|j| r.run.samples.iter().map(|s| s.u[j].abs()).fold(0.0, f64::max));
        for (j, peak) in peak_u.iter().enumerate() {
            put(&mut values, format!("{key}.max_e{}", j + 1), m.max_e[j]);
            put(&mut values, format!("{key}.l2_e{}", j + 1), m.l2_e[j]);
            put(&mut values, format!("{key}.norm{}", j + 1), r.discrete_norm[j]);
            put(&mut values, format!("{key}.e_end{}", j + 1), last.e[j].abs());
            put(&mut values, format!("{key}.peak_tau{}", j + 1), m.peak_tau[j]);
            put(&mut values, format!("{key}.peak_u{}", j + 1), *peak);
        }
        let ratio = (m.w_l2 > 0.0).then(|| m.attenuation());
        if let Some(x) = ratio {
            put(&mut values, format!("{key}.ratio"), x);
        }
        let aux = match study.law::<A>(&r.controller) {
            Law::ComputedTorque => None,
            Law::Hinf { .. } => analysis::auxiliary_ratio::<A, N>(&r.run.samples, &study.trajectory),
        };
        if let Some(x) = aux {
            put(&mut values, format!("{key}.aux_ratio"), x);
        }
        let mut row = vec![r.controller.label.clone(), r.case.label.clone()];
        row.extend(m.max_e.iter().chain(&m.l2_e).map(|x| num(*x)));
        row.push(ratio.map_or("–".into(), num));
        row.push(aux.map_or("–".into(), num));
        results.rows.push(row);
        let mut row = vec![r.controller.label.clone(), r.case.label.clone()];
        row.extend(m.peak_tau.iter().chain(&peak_u).map(|x| num(*x)));
        torques.rows.push(row);
    }
    let setup = format!(
        "Generated by `hinfgen study {}`. Integrator {}, step {} s, horizon {} s, zero initial error; {}; {} \
         (the H∞ battery below always uses the model and a continuous controller, as the certificate does). Metrics: \
         max |e| [rad]; the L2 norm ‖e‖ = sqrt(∫ e² dt) [rad·√s] integrated with the state; the discrete 2-norm \
         sqrt(Σ e(t_k)²) sampled every {} s; RMS = ‖e‖/√T.",
        study.path,
        f.integrator,
        f.step,
        f.horizon,
        match f.control_period {
            Some(p) => format!("the controllers run sampled every {p} s with zero-order hold"),
            None => "the controllers run continuously".to_owned(),
        },
        study.plant_text(),
        f.norm_sampling
    );
    let results_intro = "Every controller on every case, every joint. ‖z‖/‖w‖ is the run's measured attenuation \
        (z = [W x; √r u]); ‖u‖/‖M(K_p e + K_v ė)‖ compares the H∞ auxiliary input with the computed-torque feedback \
        over the run's samples."
        .to_owned();

    // The paper's Table 1 beside ours, every joint.
    let paper = (!f.paper_table.is_empty()).then(|| {
        let mut head = vec!["controller".to_owned(), "case".to_owned(), "paper row".to_owned()];
        for j in 1..=N {
            head.push(format!("max\\|e{j}\\| ours"));
            head.push("paper".into());
        }
        for j in 1..=N {
            head.push(format!("‖e{j}‖ discrete ours"));
            head.push("paper".into());
        }
        let mut table = Table { head, rows: Vec::new() };
        for r in runs {
            let p = f.paper_table.iter().find(|p| p.controller == r.controller.name && p.case == r.case.name);
            let mut row =
                vec![r.controller.label.clone(), r.case.label.clone(), p.map_or("–".to_owned(), |p| p.row.clone())];
            for j in 0..N {
                row.push(num(r.run.metrics.max_e[j]));
                row.push(p.map_or("–".to_owned(), |p| format!("{}", p.max_e[j])));
            }
            for j in 0..N {
                row.push(num(r.discrete_norm[j]));
                row.push(p.map_or("–".to_owned(), |p| format!("{}", p.norm[j])));
            }
            table.rows.push(row);
        }
        table
    });
    let paper_intro = format!(
        "The study file's `paper_table` rows beside the runs they name; ours: the discrete norm samples every {} s.",
        f.norm_sampling
    );

    // Steady state and poles at the end of the reference.
    let q_f = study.trajectory.at(study.trajectory.end_time()).q;
    let td_case = f.cases.iter().find(|c| c.td && c.friction == FrictionModel::None);
    let mut head = vec!["controller".to_owned()];
    head.extend(joint_heads("e", N).into_iter().map(|h| h + " steady [rad]"));
    if let Some(c) = td_case {
        head.extend((1..=N).map(|j| format!("\\|e{j}\\| at {} s, {} [rad]", f.horizon, c.label)));
    }
    head.extend(["slowest pole [1/s]", "its time constant [s]", "fastest pole [1/s]"].map(str::to_owned));
    let mut steady = Table { head, rows: Vec::new() };
    for c in &f.controllers {
        let law = study.law::<A>(c);
        if let Law::Hinf { r } = law {
            put(&mut values, format!("{}.r", c.name), r);
        }
        let mut row = vec![c.label.clone()];
        match analysis::steady_state::<A, N>(law, &plant, &q_f, &study.td) {
            Ok(ss) => {
                row.extend(ss.e.iter().map(|x| num(*x)));
                if let Some(case) = td_case {
                    let run = runs.iter().find(|r| r.controller.name == c.name && r.case.name == case.name);
                    let end = run.and_then(|r| r.run.samples.last());
                    row.extend((0..N).map(|j| end.map_or("–".into(), |s| num(s.e[j].abs()))));
                }
                let (slow, fast) = (ss.slowest(), ss.fastest());
                // A double pole (computed torque's critically damped pair) splits under the
                // Jacobian's round-off into a pair with an imaginary part of order sqrt(1e-10):
                // only an imaginary part above 0.1 % of the modulus is shown.
                let pole = |p: nalgebra::Complex<f64>| {
                    if p.im.abs() > 1e-3 * p.norm() {
                        format!("{} ± {}i", num(p.re), num(p.im.abs()))
                    } else {
                        num(p.re)
                    }
                };
                row.push(pole(slow));
                row.push(if slow.re < 0.0 { num(-1.0 / slow.re) } else { "unstable".into() });
                row.push(pole(fast));
                for j in 0..N {
                    put(&mut values, format!("{}.steady_e{}", c.name, j + 1), ss.e[j]);
                }
                put(&mut values, format!("{}.slowest_pole", c.name), slow.re);
                put(&mut values, format!("{}.slowest_time", c.name), -1.0 / slow.re);
                put(&mut values, format!("{}.fastest_pole", c.name), fast.re);
            }
            Err(m) => {
                for key in (1..=N)
                    .map(|j| format!("steady_e{j}"))
                    .chain(["slowest_pole", "slowest_time", "fastest_pole"].map(str::to_owned))
                {
                    values.insert(format!("{}.{key}", c.name), None);
                }
                row.push(m);
                row.extend(core::iter::repeat_n("–".to_owned(), steady.head.len() - 2));
            }
        }
        steady.rows.push(row);
    }
    let steady_intro = format!(
        "At the end of the reference, q_f = {} rad held at rest, each law's equilibrium error under the constant \
         T_d = {} N m on the simulated plant, friction-free (Newton's method on the torque balance \
         τ(q_f − e) = G(q_f − e) + T_d, from the generated functions), beside the error the T_d run reached at the \
         horizon, and the eigenvalues of the closed-loop error dynamics linearised at that equilibrium. A slowest \
         pole whose time constant is comparable to the horizon means the run ended before the error settled.",
        tuple(&q_f),
        tuple(&study.td)
    );
    let qs = runs[0].run.samples.iter().map(|s| s.q_ref);
    let (lo, hi) = analysis::mass_eigen_range::<A, N>(qs);
    put(&mut values, "mass.eig_min".into(), lo);
    put(&mut values, "mass.eig_max".into(), hi);
    let mass_scale = format!(
        "The controller's mass matrix M(q) along the reference has eigenvalues from {} to {} (kg·m² for revolute \
         joints): the auxiliary input u = (1/r) M(q)⁻¹ (P₂₁ e + P₂₂ ė) scales with their inverse.",
        num(lo),
        num(hi)
    );

    // Friction: the peak torque reached against F_c.
    let stroke: [f64; N] = core::array::from_fn(|j| {
        let (a, b) = runs[0]
            .run
            .samples
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), s| (a.min(s.q_ref[j]), b.max(s.q_ref[j])));
        b - a
    });
    let mut head = vec!["joint".to_owned()];
    head.extend(["F_c [N m]", "σ₀ [N m/rad]", "F_c/σ₀ [rad]", "stroke of q_ref [rad]"].map(str::to_owned));
    let mut friction_parameters = Table { head, rows: Vec::new() };
    for (j, length) in stroke.iter().enumerate() {
        friction_parameters.rows.push(vec![
            format!("{}", j + 1),
            num(fr[j].fc),
            num(fr[j].sigma0),
            num(fr[j].fc / fr[j].sigma0),
            num(*length),
        ]);
        put(&mut values, format!("friction.fc{}", j + 1), fr[j].fc);
        put(&mut values, format!("friction.sigma0{}", j + 1), fr[j].sigma0);
        put(&mut values, format!("friction.fc_over_sigma0{}", j + 1), fr[j].fc / fr[j].sigma0);
        put(&mut values, format!("stroke{}", j + 1), *length);
    }
    let friction_runs: Vec<&RunResult<N>> = runs.iter().filter(|r| r.case.friction != FrictionModel::None).collect();
    let friction = (!friction_runs.is_empty()).then(|| {
        let mut head = vec!["controller".to_owned(), "case".to_owned()];
        head.extend(joint_heads("peak \\|F", N).into_iter().map(|h| h + "\\| [N m]"));
        head.extend((1..=N).map(|j| format!("peak \\|F{j} − σ₁ qd{j}\\| / F_c")));
        let mut table = Table { head, rows: Vec::new() };
        for r in &friction_runs {
            let peak: [f64; N] =
                core::array::from_fn(|j| r.run.samples.iter().map(|s| s.friction[j].abs()).fold(0.0, f64::max));
            // Without the viscous term: Coulomb's F_c sgn(q̇), Dahl's F_d, LuGre's σ₀ z + σ₂ ż.
            let dry: [f64; N] = core::array::from_fn(|j| {
                r.run.samples.iter().map(|s| (s.friction[j] - fr[j].sigma1 * s.qd[j]).abs()).fold(0.0, f64::max)
            });
            for j in 0..N {
                let key = format!("{}.{}", r.controller.name, r.case.name);
                put(&mut values, format!("{key}.peak_friction{}", j + 1), peak[j]);
                put(&mut values, format!("{key}.peak_dry_friction{}", j + 1), dry[j]);
            }
            let mut row = vec![r.controller.label.clone(), r.case.label.clone()];
            row.extend(peak.iter().map(|x| num(*x)));
            row.extend(dry.iter().zip(&fr).map(|(p, joint)| num(p / joint.fc)));
            table.rows.push(row);
        }
        table
    });
    let friction_intro = "The friction parameters per joint, and the largest friction torque each run reached: in \
        total, and without the viscous term σ₁ q̇ against F_c (Coulomb's F_c sgn(q̇), Dahl's F_d, LuGre's σ₀ z + σ₂ ż). \
        Dahl's and LuGre's bristle states approach F_c only after a displacement of a few F_c/σ₀, so a stroke shorter \
        than that leaves them well below F_c; Coulomb's reaches F_c as soon as the joint moves."
        .to_owned();

    // Torque limits.
    let saturation = A::EFFORT.iter().any(|e| e.is_finite()).then(|| {
        let mut head = vec!["controller".to_owned(), "case".to_owned()];
        head.extend((1..=N).map(|j| format!("joint {j}")));
        let rows = runs
            .iter()
            .map(|r| {
                let mut row = vec![r.controller.label.clone(), r.case.label.clone()];
                row.extend(r.run.metrics.saturated.iter().map(|f| format!("{:.1} %", 100.0 * f)));
                row
            })
            .collect();
        Table { head, rows }
    });
    let saturation_intro = format!(
        "The commanded torque is saturated at the arm file's effort limits {} N·m. Share of the samples at the limit, per joint:",
        tuple(&A::EFFORT)
    );

    // The certificate against the battery.
    let signals = crate::study::battery::<A, N>(study.td, Some(study));
    let at = beta_star_at::<N>(A::NAME);
    let laws = battery_laws(study);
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
            let Some((_, law)) = laws.iter().find(|(l, _)| l == name) else {
                return Err(format!("{}: battery law {name:?} is not one of the study's", study.path));
            };
            // Re-run the worst signal to split ‖z‖ into ‖W x‖ and ‖√r u‖.
            let Some((_, disturbances, friction)) = signals.iter().find(|(s, _, _)| *s == worst.signal) else {
                return Err(format!("{}: battery signal {:?} is unknown", study.path, worst.signal));
            };
            let scenario = Scenario {
                trajectory: study.trajectory.clone(),
                law: *law,
                friction: *friction,
                disturbances: disturbances.clone(),
                plant: A::NOMINAL,
                effort: A::EFFORT,
                initial_error: [0.0; N],
                horizon: f.horizon,
                integrator: Integrator::Rk4 { h: f.step },
                sample_period: None,
                bound: 1e3,
            };
            let run = sim::simulate::<A, N>(&scenario).map_err(|e| format!("{}: battery re-run: {e}", study.path))?;
            let again = run.metrics.attenuation();
            if (again - worst.ratio).abs() > 1e-9 * worst.ratio {
                return Err(format!(
                    "{}: the battery's {name} / {} gave {:e}, its re-run {again:e}: the battery must use the study's horizon and step",
                    study.path, worst.signal, worst.ratio
                ));
            }
            // ‖z‖² = ‖W x‖² + ‖√r u‖²: the share of ‖z‖² that the auxiliary input carries.
            let share = if run.metrics.z_l2 > 0.0 { (run.metrics.z_u_l2 / run.metrics.z_l2).powi(2) } else { 0.0 };
            let frozen = at.and_then(|q| analysis::frozen_gain::<A, N>(*law, &q));
            let key = format!("certificate.{k}");
            put(&mut values, format!("{key}.gamma"), worst.gamma);
            put(&mut values, format!("{key}.worst_ratio"), worst.ratio);
            put(&mut values, format!("{key}.margin"), worst.gamma / worst.ratio);
            put(&mut values, format!("{key}.u_share_pct"), 100.0 * share);
            if let Some(g) = frozen {
                put(&mut values, format!("{key}.frozen_gain"), g);
                put(&mut values, format!("{key}.tightness"), g / worst.gamma);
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
             at h = {} s over {} s; ratio = ‖z‖₂/‖w‖₂ with z = [W x; √r u].",
            signals.len(),
            f.step,
            f.horizon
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

    let notes = match notes_path(study) {
        None => None,
        Some(p) => {
            let shown = p.display().to_string();
            let text = std::fs::read_to_string(&p).map_err(|e| format!("{}: notes: {shown}: {e}", study.path))?;
            Some(Notes { text: resolve_notes(text.trim_end(), &values, &shown)?, path: shown })
        }
    };

    Ok(ReportView {
        study: study.path.clone(),
        arm: f.arm.clone(),
        setup,
        results_intro,
        results,
        torques,
        paper_intro,
        paper,
        steady_intro,
        steady,
        mass_scale,
        friction_intro,
        friction_parameters,
        friction,
        saturation_intro,
        saturation,
        certificate_intro,
        certificate,
        certificate_outro,
        sections: Vec::new(),
        notes,
        figures: Vec::new(),
    })
}
